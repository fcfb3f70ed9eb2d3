// cloudsim: runs a cloud's cellular automaton headless on the GPU or the CPU
// oracle, reports the cloud fraction, and dumps state and density as .npy.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <optional>

#include "engine/cli/checks.h"
#include "engine/core/input_error.h"
#include "engine/platform/file_output.h"
#include "engine/platform/progress_line.h"
#include "modules/clouds/io/cloud_json.h"
#include "modules/clouds/io/ca_io.h"
#include "tools/cloudsim/backends.h"
#include "tools/cloudsim/projection.h"

namespace {

struct Flags {
  std::optional<std::vector<uint32_t>> size;
  uint32_t steps = 100;
  std::optional<uint32_t> seed, extinctionDelay, radius;
  std::optional<std::string> rule;
  std::optional<double> humidity, activation, extinction, topBoost;
  std::optional<std::vector<double>> wind;
  std::string cloudFile, backend = "gpu", init, dump, dumpDensity, device, snapshotPng;
  std::vector<uint32_t> snapshots;
  uint32_t reportEvery = 0;
  bool validation = false;
};

clouds::SimulationSettings settingsFrom(const Flags& f) {
  clouds::SimulationSettings s;
  if (!f.cloudFile.empty()) {
    const clouds::CloudDescription cloud = clouds::loadCloudFile(f.cloudFile);
    if (cloud.staticDensity)
      throw engine::InputError(f.cloudFile + ": density_file is a static density; cloudsim steps a simulation and has none to step");
    if (cloud.warmUpSteps > 0)
      std::cout << "note: warm_up_steps (" << cloud.warmUpSteps << ") is for scenes; cloudsim runs --steps from the initial state\n";
    if (!cloud.simulation.dynamics)
      std::cout << "note: \"dynamics\": false freezes the cloud in scenes; cloudsim steps it all the same\n";
    s = cloud.simulation;
  }
  clouds::CaConfig& ca = s.ca;
  if (f.size) {
    if (f.size->size() != 3) throw engine::InputError("--size: expected X,Y,Z");
    ca.size = {(*f.size)[0], (*f.size)[1], (*f.size)[2]};
  }
  if (f.seed) ca.seed = *f.seed;
  if (f.extinctionDelay) ca.extinctionDelay = *f.extinctionDelay;
  if (f.rule) ca.rule = clouds::parseRule(*f.rule);
  if (f.humidity) ca.probabilities.humidity = *f.humidity;
  if (f.activation) ca.probabilities.activation = *f.activation;
  if (f.extinction) ca.probabilities.extinction = *f.extinction;
  if (f.topBoost) ca.probabilities.extinctionTopBoost = *f.topBoost;
  if (f.wind) {
    if (f.wind->size() != 2) throw engine::InputError("--wind: expected BOTTOM,TOP in cells per step");
    ca.wind = {true, (*f.wind)[0], (*f.wind)[1], {}};
  }
  if (f.radius) s.densityRadius = *f.radius;
  s.densityPrecision = clouds::DensityPrecision::Float;  // dumps carry exact values
  ca.validate();
  clouds::DensityKernel::make(s.densityRadius);  // validates the radius
  return s;
}

int run(const Flags& flags) {
  const clouds::SimulationSettings settings = settingsFrom(flags);
  const clouds::CaConfig& ca = settings.ca;
  std::optional<clouds::CaState> loaded;
  if (!flags.init.empty()) loaded = clouds::loadState(flags.init, ca.size, ca.extinctionDelay);
  const clouds::CaState* initial = loaded ? &*loaded : nullptr;
  std::cout << "cloudsim: grid " << ca.size.text() << ", rule " << clouds::ruleName(ca.rule) << ", t_ext "
            << ca.extinctionDelay << ", seed " << ca.seed << ", p_hum " << ca.probabilities.humidity << ", p_act "
            << ca.probabilities.activation << ", p_ext " << ca.probabilities.extinction
            << (ca.wind.enabled ? ", wind on" : "") << ", backend " << flags.backend << "\n";
  std::unique_ptr<cloudsim::Backend> backend = flags.backend == "cpu"
                                                   ? cloudsim::makeCpuBackend(settings, initial)
                                                   : cloudsim::makeGpuBackend(settings, initial, flags.device, flags.validation);

  std::vector<uint32_t> stops = flags.snapshots;
  const uint32_t every = flags.reportEvery ? flags.reportEvery : flags.steps;
  for (uint32_t s = every; s < flags.steps; s += every) stops.push_back(s);
  stops.push_back(flags.steps);
  std::sort(stops.begin(), stops.end());
  stops.erase(std::unique(stops.begin(), stops.end()), stops.end());

  std::vector<engine::Rgba8Image> tiles;
  uint32_t done = 0;
  const auto start = std::chrono::steady_clock::now();
  auto snapshot = [&](uint32_t at) {
    if (std::find(flags.snapshots.begin(), flags.snapshots.end(), at) != flags.snapshots.end())
      tiles.push_back(cloudsim::sideProjection(ca.size, backend->density(), std::max(1, 192 / int(ca.size.y))));
  };
  snapshot(0);
  // Steps in chunks of about 1% of the run, so a terminal sees it move; the
  // automaton's result does not depend on how its steps are grouped.
  engine::ProgressLine progress("cloudsim", flags.steps);
  const uint32_t chunk = std::max(1u, flags.steps / 100);
  for (uint32_t stop : stops) {
    if (stop == 0) continue;
    while (done < stop) {
      const uint32_t count = std::min(chunk, stop - done);
      backend->step(count);
      done += count;
      progress.update(done);
    }
    progress.clear();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "step " << std::setw(6) << done << "  cloud fraction " << std::fixed << std::setprecision(4)
              << backend->state().cloudFraction() << "  (" << std::setprecision(3) << 1000.0 * seconds / done
              << " ms/step incl. readback)\n";
    snapshot(done);
  }
  if (!flags.dump.empty()) {
    clouds::saveState(flags.dump, backend->state());
    std::cout << "wrote " << flags.dump << "\n";
  }
  if (!flags.dumpDensity.empty()) {
    clouds::saveDensity(flags.dumpDensity, ca.size, backend->density());
    std::cout << "wrote " << flags.dumpDensity << "\n";
  }
  if (!flags.snapshotPng.empty()) {
    engine::writePng(flags.snapshotPng, cloudsim::horizontalStrip(tiles, 4));
    std::cout << "wrote " << flags.snapshotPng << " (" << tiles.size() << " snapshots)\n";
  }
  return backend->finish();
}

}  // namespace

int main(int argc, char** argv) {
  Flags f;
  CLI::App app{"cloudsim: the cloud cellular automaton (Fan et al. 2014) headless; dumps .npy files"};
  app.add_option("--size", f.size, "grid X,Y,Z (x lateral, y up, z downwind)")->delimiter(',')->check(CLI::Range(1u, 4096u));
  app.add_option("--steps", f.steps, "CA steps to run")->check(CLI::Range(0u, 100000000u));
  app.add_option("--seed", f.seed, "random seed");
  app.add_option("--rule", f.rule, "neighbour rule")->check(CLI::IsMember({"dobashi", "dobashi_wind", "fan2014"}));
  app.add_option("--t-ext", f.extinctionDelay, "extinction delay T_ext in steps")->check(CLI::Range(0u, 255u));
  app.add_option("--p-hum", f.humidity, "vapour supply probability at the shape's centre")->check(engine::cli::FiniteRange(0.0, 1.0));
  app.add_option("--p-act", f.activation, "random activation probability at the centre")->check(engine::cli::FiniteRange(0.0, 1.0));
  app.add_option("--p-ext", f.extinction, "extinction probability scale")->check(engine::cli::FiniteRange(0.0, 1.0));
  app.add_option("--ext-top-boost", f.topBoost, "extra extinction towards the top")->check(engine::cli::FiniteRange(0.0, 100.0));
  app.add_option("--wind", f.wind, "advection BOTTOM,TOP in cells per step")->delimiter(',')->check(engine::cli::FiniteRange(0.0, 1.0));
  app.add_option("--density-radius", f.radius, "smoothing kernel radius in cells (0: binary)")->check(CLI::Range(0u, 4u));
  app.add_option("--cloud", f.cloudFile, "cloud description (JSON), as in scene files; flags override it")->check(engine::cli::RegularFile());
  app.add_option("--backend", f.backend, "gpu or cpu")->check(CLI::IsMember({"gpu", "cpu"}));
  app.add_option("--init", f.init, "initial state (.npy uint8 (Z, Y, X, 5))")->check(engine::cli::RegularFile());
  app.add_option("--dump", f.dump, "write the final state (.npy uint8 (Z, Y, X, 5): hum, act, cld, ext, ext_timer)");
  app.add_option("--dump-density", f.dumpDensity, "write the final density (.npy float32 (Z, Y, X))");
  app.add_option("--report-every", f.reportEvery, "print the cloud fraction every N steps")->check(CLI::Range(1u, 100000000u));
  app.add_option("--snapshots", f.snapshots, "steps at which to picture the density, e.g. 0,50,200")->delimiter(',');
  app.add_option("--snapshot-png", f.snapshotPng, "PNG strip of the --snapshots side projections");
  app.add_option("--device", f.device, "Vulkan device name filter");
  app.add_flag("--validation", f.validation, "Vulkan validation layers");
  try {
    engine::cli::refuseEmptyValues(argc, argv);
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "cloudsim: " << e.what() << "\nRun with --help for the options.\n";
    return 2;
  }
  try {
    if (!f.snapshotPng.empty() && f.snapshots.empty()) throw engine::InputError("--snapshot-png needs --snapshots");
    if (f.snapshotPng.empty() && !f.snapshots.empty()) throw engine::InputError("--snapshots needs --snapshot-png (where they go)");
    // Snapshots sit side by side in one PNG: 2,001 of them made a 392192-pixel-wide image and 1 GB of memory.
    if (constexpr std::size_t kMaxSnapshots = 64; f.snapshots.size() > kMaxSnapshots)
      throw engine::InputError("--snapshots: " + std::to_string(f.snapshots.size()) + " steps to picture, at most " +
                               std::to_string(kMaxSnapshots) + " (one PNG shows them side by side)");
    for (uint32_t s : f.snapshots)
      if (s > f.steps) throw engine::InputError("--snapshots: step " + std::to_string(s) + " is beyond --steps " + std::to_string(f.steps));
    // Where the run will write can take the files, before any step is run.
    engine::checkDistinctFiles({{"--dump", f.dump}, {"--dump-density", f.dumpDensity}, {"--snapshot-png", f.snapshotPng},
                                {"--init", f.init}, {"--cloud", f.cloudFile}});
    if (!f.dump.empty()) engine::checkOutputPath(f.dump, "--dump");
    if (!f.dumpDensity.empty()) engine::checkOutputPath(f.dumpDensity, "--dump-density");
    if (!f.snapshotPng.empty()) engine::checkOutputPath(f.snapshotPng, "--snapshot-png");
    return run(f);
  } catch (const engine::InputError& e) {
    std::cerr << "cloudsim: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cloudsim: error: " << e.what() << "\n";
    return 1;
  }
}
