#include "samples/sky_scene/sky_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <initializer_list>

#include "samples/sky_scene/scene_saver.h"

namespace sky_scene {
namespace {

bool sliderDouble(const char* label, double& value, double min, double max, const char* format = "%.3f",
                  bool logarithmic = false) {
  return ImGui::SliderScalar(label, ImGuiDataType_Double, &value, &min, &max, format,
                             logarithmic ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None);
}

bool sliderUnsigned(const char* label, uint32_t& value, uint32_t min, uint32_t max) {
  return ImGui::SliderScalar(label, ImGuiDataType_U32, &value, &min, &max, "%u");
}

// One of a few values (a knob that takes only these).
template <typename T>
bool choice(const char* label, T& value, std::initializer_list<T> values) {
  char preview[32];
  std::snprintf(preview, sizeof(preview), "%g", static_cast<double>(value));
  bool changed = false;
  if (ImGui::BeginCombo(label, preview)) {
    for (const T v : values) {
      char name[32];
      std::snprintf(name, sizeof(name), "%g", static_cast<double>(v));
      if (ImGui::Selectable(name, v == value)) {
        changed = v != value;
        value = v;
      }
    }
    ImGui::EndCombo();
  }
  return changed;
}

constexpr std::size_t kFrameHistory = 240;
constexpr std::size_t kPassWindow = 60;  // frames a pass's bar is the mean of: a second at 60 Hz

}  // namespace

SkyPanel::SkyPanel(SceneEditor& editor, std::filesystem::path savePath)
    : editor_(editor), passes_(kPassWindow), cloudPasses_(kPassWindow) {
  const std::string path = savePath.string();
  std::copy_n(path.begin(), std::min(path.size(), savePath_.size() - 1), savePath_.begin());
}

bool SkyPanel::remember(const char* label, bool changed) {
  if (ImGui::IsItemVisible()) {
    const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
    widgets_[section_ + "/" + label] = {min.x, min.y, max.x, max.y, std::min(max.x, min.x + ImGui::CalcItemWidth())};
  }
  return changed;
}

template <typename Edit>
void SkyPanel::apply(Edit&& edit) {
  if (statusIsError_) status_.clear();
  statusIsError_ = false;
  try {
    edit();
  } catch (const std::exception& e) {
    status_ = e.what();
    statusIsError_ = true;
  }
}

void SkyPanel::draw(const PanelFrame& frame) {
  widgets_.clear();
  if (frame.frameSeconds > 0.0) {
    if (frameMs_.size() == kFrameHistory) frameMs_.erase(frameMs_.begin());
    frameMs_.push_back(static_cast<float>(frame.frameSeconds * 1000.0));
  }
  passes_.add(frame.passes);
  cloudPasses_.add(frame.cloudPasses);
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(std::min(390.0f, display.x - 16), display.y - 16), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.85f);
  if (ImGui::Begin("vkclouds")) {
    ImGui::PushItemWidth(-160.0f);  // room for the labels
    drawSave(frame);
    drawSun(frame.frameSeconds);
    drawCloud(frame.seconds);
    drawQuality();
    ImGui::PopItemWidth();
  }
  ImGui::End();
  // The timings in a window of their own, top right: they stay in sight however long the panel grows.
  const float width = std::min(330.0f, display.x * 0.4f);
  ImGui::SetNextWindowPos(ImVec2(display.x - width - 8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(width, 0.0f), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.7f);
  if (ImGui::Begin("timings", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) drawTimings();
  ImGui::End();
}

void SkyPanel::drawSun(double frameSeconds) {
  section_ = "sun";
  if (!ImGui::CollapsingHeader("Sun and sky", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const SceneSettings& scene = editor_.scene();
  remember("time of day", ImGui::Checkbox("time of day", &timeOfDay_));
  if (timeOfDay_) {
    ImGui::SameLine();
    remember("play", ImGui::Checkbox("play", &playing_));
    bool moved = remember("hour", ImGui::SliderFloat("hour", &hour_, 0.0f, 24.0f, "%.2f h"));
    remember("hours per second", ImGui::SliderFloat("hours per second", &hoursPerSecond_, 0.01f, 4.0f, "%.2f",
                                                    ImGuiSliderFlags_Logarithmic));
    if (playing_) {
      hour_ = static_cast<float>(std::fmod(hour_ + hoursPerSecond_ * frameSeconds, 24.0));
      moved = true;
    }
    const SunAngles sun = sunAtHour(hour_);
    if (moved) apply([&] { editor_.setSun(sun.azimuthDegrees, sun.elevationDegrees); });
  } else {
    float azimuth = scene.environment.sunAzimuthDegrees, elevation = scene.environment.sunElevationDegrees;
    bool changed = remember("azimuth", ImGui::SliderFloat("sun azimuth", &azimuth, 0.0f, 360.0f, "%.1f deg"));
    changed |= remember("elevation", ImGui::SliderFloat("sun elevation", &elevation, -10.0f, 90.0f, "%.1f deg"));
    if (changed) apply([&] { editor_.setSun(azimuth, elevation); });
  }
  float exposure = scene.tonemap.exposure;
  if (remember("exposure", ImGui::SliderFloat("exposure", &exposure, 0.05f, 20.0f, "%.2f", ImGuiSliderFlags_Logarithmic)))
    apply([&] { editor_.setExposure(exposure); });
  bool shadows = scene.cloudShadows;
  if (remember("cloud shadows", ImGui::Checkbox("cloud shadows on the ground", &shadows)))
    apply([&] { editor_.setCloudShadows(shadows); });
}

void SkyPanel::drawCloud(double seconds) {
  section_ = "cloud";
  const auto count = static_cast<uint32_t>(editor_.scene().clouds.size());
  if (count == 0 || !ImGui::CollapsingHeader("Clouds", ImGuiTreeNodeFlags_DefaultOpen)) return;
  cloud_ = std::min(cloud_, count - 1);
  if (count > 1) remember("cloud", sliderUnsigned("cloud", cloud_, 0, count - 1));
  const uint32_t source = editor_.densitySource(cloud_);
  if (source != cloud_) ImGui::Text("an instance: it shows cloud %u's density", source);
  if (editor_.scene().clouds[cloud_].isStatic)
    ImGui::TextUnformatted("a static density: no simulation");
  else
    drawSimulation(seconds);
  drawOptics();
}

void SkyPanel::drawSimulation(double seconds) {
  vkclouds::Simulation simulation = editor_.scene().clouds[cloud_].simulation;
  bool changed = remember("run", ImGui::Checkbox("run", &simulation.dynamics));
  ImGui::SameLine();
  if (remember("step", ImGui::Button("step"))) apply([&] { editor_.stepSimulation(cloud_); });
  ImGui::SameLine();
  if (remember("reset", ImGui::Button("reset"))) apply([&] { editor_.restart(cloud_, false, seconds); });
  ImGui::SameLine();
  if (remember("reseed", ImGui::Button("reseed"))) apply([&] { editor_.restart(cloud_, true, seconds); });
  const char* rules[] = {"dobashi", "dobashi_wind", "fan2014"};
  int rule = static_cast<int>(simulation.rule);
  if (remember("rule", ImGui::Combo("rule", &rule, rules, 3))) {
    simulation.rule = static_cast<vkclouds::Rule>(rule);
    changed = true;
  }
  changed |= remember("t_ext", sliderUnsigned("t_ext (steps)", simulation.extinctionDelay, 0, 30));
  changed |= remember("p_hum", sliderDouble("p_hum", simulation.humidity, 0.0, 1.0, "%.4f", true));
  changed |= remember("p_act", sliderDouble("p_act", simulation.activation, 0.0, 1.0, "%.5f", true));
  changed |= remember("p_ext", sliderDouble("p_ext", simulation.extinction, 0.0, 1.0, "%.4f", true));
  changed |= remember("ext top boost", sliderDouble("p_ext top boost", simulation.extinctionTopBoost, 0.0, 10.0, "%.2f"));
  changed |= remember("steps per second", sliderDouble("steps per second", simulation.stepsPerSecond, 0.5, 60.0, "%.1f", true));
  if (changed) apply([&] { editor_.setSimulation(cloud_, simulation); });
}

void SkyPanel::drawOptics() {
  vkclouds::Optics optics = editor_.scene().clouds[cloud_].optics;
  ImGui::Separator();
  bool changed = remember("extinction", sliderDouble("extinction (1/m)", optics.extinction, 0.001, 1.0, "%.4f", true));
  changed |= remember("albedo", sliderDouble("albedo", optics.albedo, 0.0, 1.0));
  changed |= remember("ambient", sliderDouble("ambient", optics.ambient, 0.0, 2.0));
  changed |= remember("phase g", sliderDouble("phase g", optics.phaseG, -0.95, 0.95));
  changed |= remember("phase g2", sliderDouble("second lobe g", optics.phaseG2, -0.95, 0.95));
  changed |= remember("phase weight2", sliderDouble("second lobe weight", optics.phaseWeight2, 0.0, 1.0));
  // The models in vkclouds::ScatteringModel's order, each starting from its own parameters (the optics the models
  // share stay).
  const char* models[] = {"escape", "octaves (the paper's light volume)", "orders (escape with the orders)"};
  int model = static_cast<int>(optics.model);
  if (remember("model", ImGui::Combo("multiple scattering", &model, models, 3))) {
    const vkclouds::Optics defaults = model == 0   ? vkclouds::Optics::escapeModel()
                                      : model == 1 ? vkclouds::Optics::octavesModel()
                                                   : vkclouds::Optics{};
    optics.model = defaults.model;
    optics.ambient = defaults.ambient;
    optics.octaveAttenuation = defaults.octaveAttenuation;
    optics.octaveContribution = defaults.octaveContribution;
    optics.octaveEccentricity = defaults.octaveEccentricity;
    optics.escape = defaults.escape;
    changed = true;
  }
  const bool escape = optics.model != vkclouds::ScatteringModel::Octaves;
  if (!escape) changed |= remember("forward solid angle", sliderDouble("forward cone (sr)", optics.forwardSolidAngle, 0.01, 3.0));
  changed |= remember("octaves", ImGui::SliderInt("octaves", &optics.octaves, 1, 8));
  changed |= remember("octave attenuation", sliderDouble("octave attenuation", optics.octaveAttenuation, 0.0, 1.0));
  changed |= remember("octave contribution", sliderDouble("octave contribution", optics.octaveContribution, 0.0, escape ? 4.0 : 1.0));
  changed |= remember("octave eccentricity", sliderDouble("octave eccentricity", optics.octaveEccentricity, 0.0, 1.0));
  if (escape) changed |= remember("escape", sliderDouble("escape near the surface", optics.escape, 0.0, 2.0));
  if (optics.model == vkclouds::ScatteringModel::Orders)
    changed |= remember("orders", sliderDouble("scattering orders' weight", optics.orders, 0.0, 2.0));
  if (changed) apply([&] { editor_.setOptics(cloud_, optics); });
}

void SkyPanel::drawQuality() {
  section_ = "quality";
  if (!ImGui::CollapsingHeader("Quality")) return;
  vkclouds::Quality q = editor_.scene().quality;
  bool changed = false;
  if (ImGui::BeginCombo("preset", "apply a preset")) {
    const char* names[] = {"low", "medium", "high", "ultra"};
    for (int p = 0; p < 4; ++p)
      if (ImGui::Selectable(names[p])) {
        q = vkclouds::qualityPreset(static_cast<vkclouds::QualityPreset>(p));
        changed = true;
      }
    ImGui::EndCombo();
  }
  remember("preset");
  changed |= remember("samples per voxel", sliderDouble("samples per voxel", q.samplesPerVoxel, 0.1, 8.0, "%.2f", true));
  changed |= remember("max steps", sliderUnsigned("max steps", q.maxSteps, 16, 4096));
  changed |= remember("transmittance cutoff", sliderDouble("transmittance cutoff", q.transmittanceCutoff, 0.001, 0.5, "%.3f", true));
  changed |= remember("jitter", ImGui::Checkbox("jitter", &q.jitter));
  changed |= remember("temporal", choice("temporal (1 in N pixels)", q.temporal, {1u, 4u, 16u}));
  changed |= remember("light scale", choice("light scale", q.lightScale, {1.0, 0.5, 0.25}));
  changed |= remember("light interval", sliderDouble("light interval (s)", q.lightUpdateInterval, 0.0, 2.0, "%.2f"));
  changed |= remember("light frames", sliderUnsigned("light update frames", q.lightUpdateFrames, 0, 16));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("0: as many as the update budget needs, at least 3 for an update of half of it");
  changed |= remember("scattering orders", sliderUnsigned("scattering orders an update", q.scatteringOrders, 1, 16));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the orders model's iterations a light update takes on from the last");
  changed |= remember("light cell depth", sliderDouble("light cell depth", q.lightCellDepth, 0.0, 12.0, "%.2f"));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("optical depths a light cell may span before a large grid's light stays finer (0: off)");
  changed |= remember("density radius", sliderUnsigned("density radius", q.densityRadius, 0, 4));
  // The module smooths a living simulation with the radius it started with: a new radius shows at its reset.
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("applies to a cloud when it is reset or reseeded");
  changed |= remember("render scale", choice("render scale", q.renderScale, {1.0, 0.5}));
  changed |= remember("full resolution pixels", sliderDouble("full resolution up to (px)", q.fullResolutionPixels, 0.0, 1048576.0, "%.0f", true));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("at render scale 0.5, clouds covering at most this many pixels are marched at full resolution (0: off)");
  changed |= remember("max distance", sliderDouble("max distance (m)", q.maxDistance, 1000.0, 200000.0, "%.0f", true));
  changed |= remember("update budget", sliderDouble("update budget (ms)", q.updateBudgetMs, 0.0, 20.0, "%.1f"));
  changed |= remember("catch-up steps", sliderUnsigned("catch-up steps", q.catchUpSteps, 1, 64));
  changed |= remember("lod pixels per cell", sliderDouble("lod pixels per cell", q.lodPixelsPerCell, 0.0, 8.0, "%.2f"));
  changed |= remember("lod minimum", sliderDouble("lod minimum", q.lodMinimum, 0.05, 1.0, "%.2f"));
  changed |= remember("tiny cloud pixels", sliderDouble("tiny cloud pixels", q.tinyCloudPixels, 0.0, 64.0, "%.0f"));
  changed |= remember("shadow map size", choice("shadow map size", q.shadowMapSize, {128u, 256u, 512u, 1024u, 2048u}));
  changed |= remember("shadow distance", sliderDouble("shadow distance (m)", q.shadowDistance, 1000.0, 100000.0, "%.0f", true));
  changed |= remember("inter-cloud shadows", ImGui::Checkbox("inter-cloud shadows", &q.interCloudShadows));
  if (changed) apply([&] { editor_.setQuality(q); });
}

void SkyPanel::drawTimings() {
  section_ = "timings";
  if (frameMs_.empty()) return;
  const float last = frameMs_.back(), worst = *std::max_element(frameMs_.begin(), frameMs_.end());
  ImGui::Text("frame %.1f ms (%.0f a second), worst %.1f ms", last, 1000.0f / last, worst);
  ImGui::PlotLines("##frame ms", frameMs_.data(), static_cast<int>(frameMs_.size()), 0, nullptr, 0.0f, worst * 1.1f,
                   ImVec2(300.0f, 48.0f));
  remember("frame plot");
  auto bars = [](const std::vector<PassMean>& passes) {
    double longest = 1e-6;
    for (const PassMean& pass : passes) longest = std::max(longest, pass.meanMs);
    for (const PassMean& pass : passes) {
      char label[96];
      std::snprintf(label, sizeof(label), "%s  %.2f ms", pass.name.c_str(), pass.meanMs);
      ImGui::ProgressBar(static_cast<float>(pass.meanMs / longest), ImVec2(300.0f, 0.0f), label);
    }
  };
  ImGui::TextUnformatted("GPU ms per pass, mean of the last second");
  bars(passes_.means());
  const std::vector<PassMean> module = cloudPasses_.means();
  if (!module.empty()) {
    ImGui::TextUnformatted("inside \"clouds\": the module's passes");
    bars(module);
  }
}

void SkyPanel::drawSave(const PanelFrame& frame) {
  section_ = "save";
  ImGui::InputText("##scene file", savePath_.data(), savePath_.size());
  remember("file");
  ImGui::SameLine();
  if (remember("save scene", ImGui::Button("save scene"))) {
    const std::filesystem::path file(savePath_.data());
    apply([&] {
      saveSceneFile(file, editor_.snapshot(frame.camera, frame.seconds));
      status_ = "saved " + file.string() + " (sky_scene --scene loads it)";
    });
  }
  if (!status_.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(statusIsError_ ? ImVec4(1.0f, 0.45f, 0.4f, 1.0f) : ImVec4(0.5f, 1.0f, 0.5f, 1.0f), "%s", status_.c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::TextDisabled("F12 screenshot, Tab hides the panel");
}

}  // namespace sky_scene
