#include "modules/clouds/light/cloud_light.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/gpu/buffer_view.h"
#include "engine/gpu/context.h"
#include "engine/gpu/transfer.h"

namespace clouds {
namespace {

bool sameScattering(const Scattering& a, const Scattering& b) {
  return a.extinction == b.extinction && a.albedo == b.albedo && a.forwardSolidAngle == b.forwardSolidAngle &&
         a.multiple.model == b.multiple.model &&
         a.phase.g1 == b.phase.g1 && a.phase.g2 == b.phase.g2 && a.phase.weight2 == b.phase.weight2;
}

}  // namespace

CloudLight::CloudLight(engine::GpuContext& context, const LightSweepKernel& kernel, const GridSize& densitySize,
                       const LightSettings& settings, std::string name)
    : context_(context),
      kernel_(kernel),
      settings_(settings),
      name_(std::move(name)),
      size_(lightGridSize(densitySize, settings.resolutionScale)),
      stepSamples_(lightStepSamples(densitySize, size_)) {
  const bool spread = settings.updateFrames > 1 && settings.method == LightSweepMethod::Rays;
  for (int i = 0; i < (spread ? 2 : 1); ++i)
    images_.emplace_back(context,
                         // Floats: the per-slice sweep's buffer copies straight in (a copy cannot convert to half).
                         engine::ImageDesc::image3D({size_.x, size_.y, size_.z}, kLightFormat,
                                                    VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                                        VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT),
                         name_ + " light " + std::to_string(i));
  if (spread)  // each ray's light from one range of steps to the next
    carry_.emplace(context, engine::BufferDesc{LightSweepKernel::rayCarryBytes(size_), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT},
                   name_ + " light rays carried");
  if (settings.method != LightSweepMethod::PerSlice) return;
  buffer_.emplace(context,
                  engine::BufferDesc{size_.voxels() * 4 * sizeof(float),
                                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT |
                                         VK_BUFFER_USAGE_TRANSFER_SRC_BIT},  // copied into the light image
                  name_ + " light");
  bufferTexels_ = engine::createBufferView(context, *buffer_, kLightFormat, name_ + " light texels");
}

bool CloudLight::edited(const Inputs& in) const {
  return last_ && (in.boxSize != last_->boxSize || in.orientation != last_->orientation ||
                   !sameScattering(in.scattering, last_->scattering));
}

float CloudLight::blendToLight(const Inputs& in, uint32_t frames) const {
  const double start = staged_ ? last_->seconds : in.seconds, frame = in.frameSeconds;
  // An update starts the interval after the last one started, and not before that one's last frame.
  const double period = std::max(settings_.updateInterval * in.intervalScale, frames * frame);
  const double shownFrom = start + (frames - 1) * frame, shownUntil = shownFrom + std::max(period - frame, 0.0);
  const double ahead = in.blendPerSecond * (0.5 * (shownFrom + shownUntil) - in.seconds);
  return static_cast<float>(std::clamp(static_cast<double>(in.densityBlend) + ahead, 0.0, 1.0));
}

bool CloudLight::needsUpdate(const Inputs& in) const {
  if (staged_) return false;
  if (!last_) return true;
  if (in.sunDirection != last_->sunDirection || edited(in)) return true;
  const bool changed = densityChangedSince_ || in.densityChanged || in.sunlitVersion != last_->sunlitVersion;
  return changed && in.seconds - last_->seconds >= settings_.updateInterval * in.intervalScale;
}

engine::ImageHandle CloudLight::importImage(engine::RenderGraph& graph) { return importImage(graph, front_); }

engine::ImageHandle CloudLight::importImage(engine::RenderGraph& graph, uint32_t index) {
  return graph.importImage(name_ + " light image " + std::to_string(index), engine::importOf(images_[index], tracking_[index]));
}

engine::ImageHandle CloudLight::importSky(engine::RenderGraph& graph, uint32_t index) {
  while (skyImages_.size() < images_.size())
    skyImages_.emplace_back(context_,
                            engine::ImageDesc::image3D({size_.x, size_.y, size_.z}, kSkyOrdersFormat,
                                                       VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                                           VK_IMAGE_USAGE_TRANSFER_SRC_BIT),
                            name_ + " sky orders " + std::to_string(skyImages_.size()));
  return graph.importImage(name_ + " sky orders " + std::to_string(index),
                           engine::importOf(skyImages_[index], skyTracking_[index]));
}

CloudLight::Images CloudLight::sampled(engine::RenderGraph& graph, engine::ImageHandle light) {
  return {light, holdsOrders() ? importSky(graph, front_) : light};
}

CloudLight::Images CloudLight::addPasses(engine::RenderGraph& graph, const Inputs& inputs, Allow allow) {
  const engine::ImageHandle image = importImage(graph);
  densityChangedSince_ = densityChangedSince_ || inputs.densityChanged;
  if (staged_)  // an update under way goes on; what changes meanwhile waits for the next one
    return allow == Allow::SampleOnly ? sampled(graph, image) : addStage(graph, inputs, image);
  const bool due = needsUpdate(inputs) && (allow == Allow::Update || !lit());
  if (!due) return sampled(graph, image);
  // An edit shows at once; what changes all the time (the density, the sun, the shadow above) may be spread.
  const bool spread = framesPerUpdate() > 1 && !edited(inputs);
  const uint32_t iterations = orderIterations(inputs);
  last_ = inputs;
  densityChangedSince_ = false;

  // (A spread update's units each take their own frame's blend: addStage.)
  LightSweepParams params{size_, inputs.boxSize, inputs.sunDirection, inputs.scattering, blendToLight(inputs, 1)};
  params.boxMin = inputs.boxMin;
  params.orientation = inputs.orientation;
  params.method = settings_.method;
  params.stepSamples = stepSamples_;
  if (inputs.sunlit) params.worldToMap = inputs.sunlit->worldToMap;
  if (spread) {  // a first light is whole at once: there is none to show meanwhile
    staged_ = plannedStages(params, inputs, iterations);
    return addStage(graph, inputs, image);
  }
  ++sweeps_;
  Inputs whole = inputs;
  whole.densityBlend = params.densityBlend;
  if (!buffer_) {
    struct Rays {
      engine::ImageHandle density, light, sunlit;
    };
    const engine::ImageHandle swept = graph.addPass<Rays>(
        name_ + " light sweep",  // the kind of pass hosts see in lastFrameTimes, whichever the method
        [&](engine::PassBuilder& b, Rays& d) {
          d.density = b.read(inputs.densityPairs, engine::Access::ComputeSampled);
          d.light = b.write(image, engine::Access::ComputeStorageWrite);  // every cell
          if (inputs.sunlit) d.sunlit = b.read(inputs.sunlit->map, engine::Access::ComputeSampled);
        },
        [this, params, shadowed = inputs.sunlit.has_value()](const engine::PassResources& r, const Rays& d, VkCommandBuffer cmd) {
          LightSweepParams p = params;
          if (shadowed) p.sunlitMap = r.view(d.sunlit);
          kernel_.record(cmd, r.view(d.density), {.image = r.view(d.light)}, p);
        }).light;
    return addVisibility(graph, swept, whole, iterations);
  }
  const engine::BufferHandle buffer = graph.importBuffer(name_ + " light buffer", engine::importOf(*buffer_, bufferTracking_));
  struct Sweep {
    engine::ImageHandle density;
    engine::BufferHandle light;
    engine::ImageHandle sunlit;
  };
  const Sweep& sweep = graph.addPass<Sweep>(
      name_ + " light sweep",
      [&](engine::PassBuilder& b, Sweep& d) {
        d.density = b.read(inputs.densityPairs, engine::Access::ComputeSampled);
        // Every voxel is written; each slice reads the one before it through a texel view.
        d.light = b.write(buffer, engine::Access::ComputeSampledStorageWrite);
        if (inputs.sunlit) d.sunlit = b.read(inputs.sunlit->map, engine::Access::ComputeSampled);
      },
      [this, params, shadowed = inputs.sunlit.has_value()](const engine::PassResources& r, const Sweep& d,
                                                           VkCommandBuffer cmd) {
        LightSweepParams p = params;
        if (shadowed) p.sunlitMap = r.view(d.sunlit);
        kernel_.record(cmd, r.view(d.density), {.buffer = r.buffer(d.light), .texels = bufferTexels_.get()}, p);
      });
  struct Upload {
    engine::BufferHandle light;
    engine::ImageHandle image;
  };
  const engine::ImageHandle uploaded = graph.addPass<Upload>(
      name_ + " light upload",
      [&](engine::PassBuilder& b, Upload& d) {
        d.light = b.read(sweep.light, engine::Access::TransferSrc);
        d.image = b.write(image, engine::Access::TransferDst);
      },
      [this](const engine::PassResources& r, const Upload& d, VkCommandBuffer cmd) {
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {size_.x, size_.y, size_.z};
        context_.vk().CmdCopyBufferToImage(cmd, r.buffer(d.light), r.image(d.image), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
      }).image;
  return addVisibility(graph, uploaded, whole, iterations);
}

CloudLight::Images CloudLight::addVisibility(engine::RenderGraph& graph, engine::ImageHandle image, const Inputs& inputs,
                                             uint32_t iterations) {
  if (!inputs.scattering.multiple.escapes()) return {image, image};  // the octaves model does not read it
  struct Visibility {
    engine::ImageHandle density, light;
    engine::BufferHandle scratch;
  };
  const engine::BufferHandle scratch = importScratch(graph);
  const Visibility& visible = graph.addPass<Visibility>(
      name_ + " light visibility",
      [&](engine::PassBuilder& b, Visibility& d) {
        d.density = b.read(inputs.densityPairs, engine::Access::ComputeSampled);
        d.light = b.write(image, engine::Access::ComputeStorageReadWrite);  // keeps the sweep's two channels
        d.scratch = b.write(scratch, engine::Access::ComputeSampledStorageWrite);
      },
      [this, boxSize = inputs.boxSize, extinction = inputs.scattering.extinction, blend = inputs.densityBlend,
       orientation = inputs.orientation](const engine::PassResources& r, const Visibility& d, VkCommandBuffer cmd) {
        kernel_.visibility().record(cmd, r.view(d.density), r.view(d.light), *scratch_, size_, boxSize, extinction, blend,
                                    orientation);
      });
  if (iterations == 0) return {visible.light, visible.light};
  struct Orders {
    engine::ImageHandle light, sky;
    engine::BufferHandle scratch, orders;
  };
  const engine::BufferHandle orders = importOrders(graph);
  const engine::ImageHandle sky = importSky(graph, front_);
  const Orders& passed = graph.addPass<Orders>(
      name_ + " light orders",
      [&](engine::PassBuilder& b, Orders& d) {
        d.light = b.write(visible.light, engine::Access::ComputeStorageReadWrite);  // keeps the other three channels
        d.sky = b.write(sky, engine::Access::ComputeStorageWrite);  // every cell, by each iteration's z pass
        d.scratch = b.read(visible.scratch, engine::Access::ComputeSampled);
        d.orders = b.write(orders, engine::Access::ComputeSampledStorageReadWrite);
      },
      [this, params = ordersParams(inputs), iterations](const engine::PassResources& r, const Orders& d, VkCommandBuffer cmd) {
        kernel_.orders().record(cmd, r.view(d.light), r.view(d.sky), *scratch_, *orders_, params, 0,
                                iterations * LightOrdersKernel::kPassesPerIteration);
      });
  return {passed.light, passed.sky};
}

uint32_t CloudLight::orderIterations(const Inputs& inputs) const {
  if (inputs.scattering.multiple.model != ScatteringModel::Orders) return 0;
  const bool whole = !ordersStarted_ || edited(inputs);  // a first light, or an edit (which shows at once)
  return whole ? firstLightOrders(size_, settings_.ordersPerUpdate) : settings_.ordersPerUpdate;
}

LightOrdersKernel::Params CloudLight::ordersParams(const Inputs& inputs) {
  const LightOrdersKernel::Params params{size_, inputs.boxSize, inputs.scattering.extinction, inputs.scattering.albedo,
                                         !ordersStarted_};
  ordersStarted_ = true;
  return params;
}

engine::BufferHandle CloudLight::importOrders(engine::RenderGraph& graph) {
  if (!orders_) orders_.emplace(context_, size_, name_ + " light orders");
  return graph.importBuffer(name_ + " light orders", engine::importOf(orders_->buffer(), ordersTracking_));
}

engine::BufferHandle CloudLight::importScratch(engine::RenderGraph& graph) {
  if (!scratch_) scratch_.emplace(context_, size_, name_ + " visibility scratch");
  return graph.importBuffer(name_ + " visibility scratch", engine::importOf(scratch_->buffer(), scratchTracking_));
}

std::vector<float> CloudLight::read(LightChannel channel) {
  const bool orders = holdsOrders();
  if ((channel == LightChannel::Orders || channel == LightChannel::SkyOrders) && !orders)
    throw std::logic_error(name_ + ": only the orders model's light holds orders");
  if (channel == LightChannel::SkyOrders)
    return engine::readImageAs<float>(context_, skyImages_[front_], skyTracking_[front_].layout);
  const std::vector<float> texels = engine::readImageAs<float>(context_, images_[front_], tracking_[front_].layout);
  std::vector<float> values(size_.voxels());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const float* texel = &texels[4 * i];
    switch (channel) {
      case LightChannel::Light: values[i] = orders ? std::exp2(texel[3]) : texel[0]; break;
      case LightChannel::OwnShare: values[i] = texel[1]; break;
      case LightChannel::Visibility: values[i] = texel[2]; break;
      case LightChannel::Orders: values[i] = texel[0]; break;
      case LightChannel::SkyOrders: break;  // read above
    }
  }
  return values;
}

}  // namespace clouds
