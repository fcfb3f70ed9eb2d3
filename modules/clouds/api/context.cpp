// vkclouds::Context's entry points: each checks its arguments, runs through
// guarded() (no exception crosses the API) and reports errors to the host's
// message callback as well as returning them.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "engine/core/input_error.h"
#include <glm/gtc/packing.hpp>

#include "engine/gpu/transfer.h"
#include "engine/gpu/vk_check.h"
#include "modules/clouds/api/api_errors.h"
#include "modules/clouds/api/context_impl.h"
#include "modules/clouds/api/conversion.h"
#include "modules/clouds/api/device_requirements.h"

namespace vkclouds {
namespace {

Error reported(const Context::Impl& impl, Error error) {
  if (error) impl.message(Severity::Error, error.message());
  return error;
}

}  // namespace

std::vector<std::string> Context::requirements() { return clouds::api::deviceRequirements(); }

Context::Context(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Context::~Context() = default;

Error Context::create(const ContextDesc& desc, std::unique_ptr<Context>& context) {
  Error error = clouds::api::guarded("vkclouds::Context::create", [&] {
    if (desc.framesInFlight < 1 || desc.framesInFlight > 8)
      throw engine::InputError("framesInFlight must be 1 to 8, got " + std::to_string(desc.framesInFlight));
    const std::vector<std::string> missing = clouds::api::missingRequirements(desc.device);
    if (!missing.empty()) {
      std::string list;
      for (const std::string& item : missing) list += (list.empty() ? "" : "; ") + item;
      throw clouds::api::MissingFeatureError("the host's device does not meet the module's needs: " + list);
    }
    context.reset(new Context(std::make_unique<Impl>(desc, clouds::api::toModule(desc.quality))));
  });
  if (error && desc.onMessage) desc.onMessage(desc.messageUser, Severity::Error, error.message().c_str());
  return error;
}

Error Context::addCloud(const CloudDesc& desc, CloudId& id) {
  return reported(*impl_, clouds::api::guarded("vkclouds::Context::addCloud", [&] {
    const uint64_t value = impl_->nextId;
    impl_->cloudsById[value] = {impl_->makeCloud(desc, value), impl_->seconds, impl_->seconds};
    ++impl_->nextId;
    id = CloudId{value};
  }));
}

Error Context::addInstance(CloudId source, const Placement& placement, CloudId& id) {
  return reported(*impl_, clouds::api::guarded("vkclouds::Context::addInstance", [&] {
    const clouds::api::CloudEntry& from = impl_->cloud(source, "addInstance");
    const uint64_t value = impl_->nextId;
    auto instance = std::make_shared<clouds::CloudInstance>(*from.instance, clouds::api::toModule(placement), impl_->quality,
                                                            "cloud " + std::to_string(value));
    impl_->cloudsById[value] = {std::move(instance), impl_->seconds, from.densityAddedAt};
    ++impl_->nextId;
    id = CloudId{value};
  }));
}

Error Context::updateCloud(CloudId id, const CloudDesc& desc) {
  return reported(*impl_, clouds::api::guarded("vkclouds::Context::updateCloud", [&] {
    clouds::api::CloudEntry& entry = impl_->cloud(id, "updateCloud");
    auto replacement = impl_->makeCloud(desc, id.value);  // first, so a bad description changes nothing
    impl_->retired.add(impl_->retireStamp(), std::move(entry.instance));
    entry = {std::move(replacement), impl_->seconds, impl_->seconds};
  }));
}

Error Context::setPlacement(CloudId id, const Placement& placement) {
  return reported(*impl_, clouds::api::guarded("vkclouds::Context::setPlacement", [&] {
    clouds::api::CloudEntry& entry = impl_->cloud(id, "setPlacement");
    std::unique_ptr<clouds::CloudLight> old =
        entry.instance->setPlacement(clouds::api::toModule(placement), impl_->seconds - entry.addedAt, impl_->quality);
    if (old) impl_->retired.add(impl_->retireStamp(), std::shared_ptr<void>(std::move(old)));  // frames in flight may read it
  }));
}

namespace {

// The simulation `cloud` shows; InputError for a static density.
clouds::CloudSimulation& simulationOf(const clouds::api::CloudEntry& entry, CloudId id) {
  clouds::CloudSimulation* simulation = entry.instance->simulation();
  if (!simulation) throw engine::InputError("cloud " + std::to_string(id.value) + " shows a static density: it has no simulation");
  return *simulation;
}

// What only a simulation's start uses must stay as it is in a simulation that goes on.
void checkStartUnchanged(const clouds::CloudDescription& now, const clouds::CloudDescription& asked, uint32_t densityRadius) {
  const clouds::CaConfig& a = asked.simulation.ca;
  const clouds::CaConfig& b = now.simulation.ca;
  const char* changed = nullptr;
  if (a.size != b.size) changed = "the grid";
  else if (a.seed != b.seed) changed = "the seed";
  else if (a.initial.dobashiThresholds != b.initial.dobashiThresholds || a.initial.humidity != b.initial.humidity ||
           a.initial.activation != b.initial.activation)
    changed = "the initial state";
  else if (asked.warmUpSteps != now.warmUpSteps) changed = "warmUpSteps";
  else if (asked.simulation.densityPrecision != now.simulation.densityPrecision) changed = "floatDensity";
  else if (asked.densityRadiusGiven && asked.simulation.densityRadius != densityRadius) changed = "densityRadius";
  if (changed)
    throw engine::InputError(std::string(changed) + " changed: it shapes how a simulation starts (updateCloud starts it again)");
}

}  // namespace

Error Context::setSimulation(CloudId id, const Simulation& simulation) {
  return reported(*impl_, clouds::api::guarded("vkclouds::Context::setSimulation", [&] {
    clouds::api::CloudEntry& entry = impl_->cloud(id, "setSimulation");
    clouds::CloudSimulation& current = simulationOf(entry, id);
    CloudDesc asked = clouds::api::toPublic(entry.instance->description());
    asked.simulation = simulation;
    const clouds::CloudDescription next = clouds::api::toModule(asked);  // checks every value
    checkStartUnchanged(entry.instance->description(), next, current.settings().densityRadius);
    clouds::SimulationSettings settings = current.settings();
    settings.ca = next.simulation.ca;
    settings.stepsPerSecond = next.simulation.stepsPerSecond;
    settings.dynamics = next.simulation.dynamics;
    const std::shared_ptr<clouds::CloudSimulation> continued = current.continued(settings);
    const clouds::CloudSimulation* shown = &current;
    for (auto& [value, other] : impl_->cloudsById) {
      if (other.instance->simulation() != shown) continue;
      impl_->retired.add(impl_->retireStamp(), other.instance->showSimulation(continued));  // frames in flight may use it
      other.densityAddedAt = impl_->seconds;  // the continued simulation's clock starts now
    }
  }));
}

Error Context::stepSimulation(CloudId id, uint32_t steps) {
  return reported(*impl_, clouds::api::guarded("vkclouds::Context::stepSimulation", [&] {
    if (steps < 1 || steps > 10000) throw engine::InputError("steps must be 1 to 10000, got " + std::to_string(steps));
    simulationOf(impl_->cloud(id, "stepSimulation"), id).runSteps(steps);
  }));
}

Error Context::setOptics(CloudId id, const Optics& optics) {
  return reported(*impl_, clouds::api::guarded("vkclouds::Context::setOptics", [&] {
    std::unique_ptr<clouds::CloudLight> old =
        impl_->cloud(id, "setOptics").instance->setScattering(clouds::api::toModule(optics), impl_->quality);
    if (old) impl_->retired.add(impl_->retireStamp(), std::shared_ptr<void>(std::move(old)));  // frames in flight may read it
  }));
}

Error Context::removeCloud(CloudId id) {
  return reported(*impl_, clouds::api::guarded("vkclouds::Context::removeCloud", [&] {
    clouds::api::CloudEntry& entry = impl_->cloud(id, "removeCloud");
    impl_->retired.add(impl_->retireStamp(), std::move(entry.instance));
    impl_->tinyAtlas->release(id.value);
    impl_->cloudsById.erase(id.value);
  }));
}

uint32_t Context::cloudCount() const { return static_cast<uint32_t>(impl_->cloudsById.size()); }

Error Context::setQuality(const Quality& quality) {
  return reported(*impl_, clouds::api::guarded("vkclouds::Context::setQuality", [&] {
    const clouds::CloudQuality next = clouds::api::toModule(quality);
    const bool relight = next.lightScale != impl_->quality.lightScale ||
                         next.lightUpdateInterval != impl_->quality.lightUpdateInterval ||
                         next.lightUpdateFrames != impl_->quality.lightUpdateFrames ||
                         next.lightSweep != impl_->quality.lightSweep ||
                         next.scatteringOrders != impl_->quality.scatteringOrders ||
                         next.lightCellDepth != impl_->quality.lightCellDepth ||
                         (next.lightUpdateFrames == 0 && next.updateBudgetMs != impl_->quality.updateBudgetMs);
    impl_->quality = next;
    if (!relight) return;
    for (auto& [value, entry] : impl_->cloudsById)
      impl_->retired.add(impl_->retireStamp(), std::shared_ptr<void>(entry.instance->rebuildLight(next)));
  }));
}

Quality Context::quality() const { return clouds::api::toPublic(impl_->quality); }

Error Context::update(double seconds) {
  return reported(*impl_, clouds::api::guarded("vkclouds::Context::update", [&] {
    if (!std::isfinite(seconds)) throw engine::InputError("seconds must be finite, got " + std::to_string(seconds));
    if (seconds < impl_->seconds)
      throw clouds::api::UsageError("time went back from " + std::to_string(impl_->seconds) + " to " +
                                    std::to_string(seconds) + " s");
    impl_->seconds = seconds;
  }));
}

Error Context::record(VkCommandBuffer commandBuffer, const View& view, const Targets& targets) {
  return reported(*impl_, clouds::api::guarded("vkclouds::Context::record", [&] { impl_->record(commandBuffer, view, targets); }));
}

Error Context::recordShadows(VkCommandBuffer commandBuffer, const View& view, ShadowMap& map) {
  return reported(*impl_, clouds::api::guarded("vkclouds::Context::recordShadows",
                                               [&] { impl_->recordShadows(commandBuffer, view, map); }));
}

MemoryReport Context::memory() const {
  const engine::MemoryAllocator& memory = impl_->gpu->memory();
  return {memory.usedBytes(), memory.allocationCount()};
}

std::vector<PassTime> Context::lastFrameTimes() const { return impl_->lastTimes; }

FrameStats Context::lastFrameStats() const { return impl_->lastStats; }

Error Context::cloudStatus(CloudId id, CloudStatus& status) const {
  return reported(*impl_, clouds::api::guarded("vkclouds::Context::cloudStatus", [&] {
    const clouds::api::CloudEntry& entry = impl_->cloud(id, "cloudStatus");
    status = {entry.culled, entry.instance->steps(), entry.instance->lightUpdates(),
              std::max(entry.stepsWaited, entry.lightWaited), entry.instance->levelOfDetail(),
              entry.instance->light().size().voxels(), entry.instance->light().updateFrames()};
  }));
}

Error Context::readShadowMap(std::vector<float>& values, uint32_t& size) {
  return reported(*impl_, clouds::api::guarded("vkclouds::Context::readShadowMap", [&] {
    const clouds::api::FrameSlot* slot = impl_->lastShadowSlot;
    if (slot == nullptr || !slot->shadow) throw clouds::api::UsageError("readShadowMap: no shadow map was recorded");
    VK_CHECK(impl_->gpu->vk().QueueWaitIdle(impl_->gpu->queue()));
    const std::vector<std::byte> bytes = engine::readImage(*impl_->gpu, *slot->shadow, slot->shadowState.layout);
    size = slot->shadow->desc().extent.width;
    values.resize(bytes.size() / 2);
    for (std::size_t i = 0; i < values.size(); ++i) {
      uint16_t half;
      std::memcpy(&half, bytes.data() + 2 * i, 2);
      values[i] = glm::unpackHalf1x16(half);
    }
  }));
}

Error Context::readLightVolume(CloudId id, std::vector<float>& values, uint32_t size[3]) {
  return reported(*impl_, clouds::api::guarded("vkclouds::Context::readLightVolume", [&] {
    if (size == nullptr) throw engine::InputError("size is null");
    clouds::CloudLight& light = impl_->cloud(id, "readLightVolume").instance->light();
    VK_CHECK(impl_->gpu->vk().QueueWaitIdle(impl_->gpu->queue()));
    values = light.read();
    size[0] = light.size().x;
    size[1] = light.size().y;
    size[2] = light.size().z;
  }));
}

Error Context::readDensity(CloudId id, std::vector<float>& values, uint32_t size[3], Vec3& boxMin, Vec3& boxSize) {
  return reported(*impl_, clouds::api::guarded("vkclouds::Context::readDensity", [&] {
    if (size == nullptr) throw engine::InputError("size is null");
    const clouds::api::CloudEntry& entry = impl_->cloud(id, "readDensity");
    const clouds::CloudInstance& cloud = *entry.instance;
    VK_CHECK(impl_->gpu->vk().QueueWaitIdle(impl_->gpu->queue()));
    values = cloud.simulation() ? cloud.simulation()->readDensity() : cloud.description().staticDensity->values;
    size[0] = cloud.grid().x;
    size[1] = cloud.grid().y;
    size[2] = cloud.grid().z;
    boxMin = clouds::api::toPublic(cloud.boxMin(std::max(0.0, impl_->seconds - entry.addedAt)));
    boxSize = clouds::api::toPublic(cloud.boxSize());
  }));
}

}  // namespace vkclouds
