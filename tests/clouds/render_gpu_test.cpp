// Lighting and ray marching on the GPU against the CPU references, and the
// numerical extremes: everything finite, transmittance in [0, 1], light never
// above the incident light.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "tests/support/cloud_harness.h"
#include "tests/support/gpu_test.h"

namespace clouds {
namespace {

using testing::CloudHarness;
using testing::HarnessCloud;
using testing::HarnessResult;
using testing::HarnessScene;

class CloudRenderTest : public engine::testing::GpuTestWith<CloudHarness> {
 protected:
  static HarnessScene baseScene() {
    HarnessScene scene;
    scene.camera.position = {0.0f, 950.0f, 600.0f};
    scene.camera.yawDegrees = 0.0f;
    scene.camera.pitchDegrees = 0.0f;
    scene.scattering.extinction = 0.02;
    scene.quality.jitter = false;
    scene.quality.lightScale = 1.0;
    return scene;
  }

  // Finite, non-negative radiance and transmittance in [0, 1] everywhere; light in [0, 1].
  static void expectSane(const HarnessResult& r, const std::string& what) {
    for (const glm::vec4& p : r.pixels) {
      ASSERT_TRUE(std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b) && std::isfinite(p.a)) << what;
      ASSERT_GE(std::min({p.r, p.g, p.b}), 0.0f) << what;
      ASSERT_GE(p.a, 0.0f) << what;
      ASSERT_LE(p.a, 1.0f) << what;
    }
    for (float l : r.light) {
      ASSERT_TRUE(std::isfinite(l)) << what;
      ASSERT_GE(l, 0.0f) << what;
      ASSERT_LE(l, 1.0f) << what;
    }
  }

  // The CPU march of the centre pixel: transmittance never rises and stays in [0, 1].
  static CpuMarch expectMonotoneCentre(const HarnessResult& r, const HarnessScene& scene, const std::string& what) {
    const CpuMarch march = r.cpuPixel(scene.extent.width / 2, scene.extent.height / 2, scene.extent, scene.quality);
    double previous = 1.0;
    for (double t : march.transmittances) {
      EXPECT_LE(t, previous) << what;
      EXPECT_GE(t, 0.0) << what;
      previous = t;
    }
    EXPECT_TRUE(std::isfinite(march.radiance.r + march.radiance.g + march.radiance.b)) << what;
    return march;
  }
};

TEST_F(CloudRenderTest, LightVolumeMatchesTheCpuForEveryScaleAndSun) {
  for (double scale : {1.0, 0.5, 0.25})
    for (const glm::vec2 sun : {glm::vec2(0, 90), glm::vec2(90, 0), glm::vec2(35, 40), glm::vec2(200, 12), glm::vec2(-60, -20)}) {
      HarnessScene scene = baseScene();
      scene.quality.lightScale = scale;
      scene.scattering.extinction = 0.05;
      scene.environment.sunAzimuthDegrees = sun.x;
      scene.environment.sunElevationDegrees = sun.y;
      const HarnessResult r = shared().render(scene);
      ASSERT_EQ(r.light.size(), r.cpuLight.size());
      double worst = 0.0;
      for (std::size_t i = 0; i < r.light.size(); ++i) worst = std::max(worst, std::abs(r.light[i] - r.cpuLight[i]));
      EXPECT_LT(worst, 5e-3) << "scale " << scale << " sun " << sun.x << "/" << sun.y;
    }
}

TEST_F(CloudRenderTest, RayMarchMatchesTheCpuPerPixel) {
  // The model, the octave count and a = 1/2 are specialization constants of the march: the orders model (the
  // default) with its 3 octaves and its single scattering (and the orders); the escape model with 8 octaves; the
  // octaves model with 3 octaves halving, single scattering (the paper's model), the most octaves with a != 1/2.
  struct Case {
    double samples;
    int octaves;
    double attenuation;
    ScatteringModel model;
  };
  for (const Case& march : {Case{1.0, 3, 0.42, ScatteringModel::Orders}, Case{2.5, 1, 0.42, ScatteringModel::Orders},
                            Case{1.0, 8, 0.7, ScatteringModel::Escape}, Case{1.0, 3, 0.5, ScatteringModel::Octaves},
                            Case{2.5, 1, 0.5, ScatteringModel::Octaves}, Case{1.0, 8, 0.7, ScatteringModel::Octaves}}) {
    HarnessScene scene = baseScene();
    scene.quality.samplesPerVoxel = march.samples;
    if (march.model == ScatteringModel::Octaves) scene.scattering.multiple = MultipleScattering::octavesModel();
    if (march.model == ScatteringModel::Escape) scene.scattering.multiple = MultipleScattering::escapeModel();
    scene.scattering.multiple.octaves = march.octaves;
    scene.scattering.multiple.attenuation = march.attenuation;
    scene.scattering.phase.weight2 = 0.3;  // a two-lobe phase
    const HarnessResult r = shared().render(scene);
    expectSane(r, "comparison");
    int hits = 0;
    for (uint32_t y = 0; y < scene.extent.height; y += 3)
      for (uint32_t x = 0; x < scene.extent.width; x += 3) {
        const CpuMarch cpu = r.cpuPixel(x, y, scene.extent, scene.quality);
        const glm::vec4 gpu = r.pixels[y * scene.extent.width + x];
        hits += cpu.samples > 0;
        EXPECT_NEAR(gpu.a, cpu.transmittance, 0.005) << x << "," << y;
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(gpu[c], cpu.radiance[c], 0.005 + 0.01 * cpu.radiance[c]) << x << "," << y << " channel " << c;
      }
    EXPECT_GT(hits, 20) << "the cloud should cover part of the image";
    double worstRadiance = 0.0, worstTransmittance = 0.0, peak = 0.0;
    for (uint32_t y = 0; y < scene.extent.height; ++y)
      for (uint32_t x = 0; x < scene.extent.width; ++x) {
        const CpuMarch cpu = r.cpuPixel(x, y, scene.extent, scene.quality);
        const glm::vec4 gpu = r.pixels[y * scene.extent.width + x];
        worstRadiance = std::max(worstRadiance, std::abs(gpu.r - cpu.radiance.r));
        worstTransmittance = std::max(worstTransmittance, std::abs(gpu.a - cpu.transmittance));
        peak = std::max(peak, cpu.radiance.r);
      }
    std::printf("%s model, samples/voxel %.1f, %d octaves, a %.2f: %d of %u pixels hit; max |radiance difference| %.4f (peak %.3f), "
                "transmittance %.4f\n",
                march.model == ScatteringModel::Orders ? "orders" : march.model == ScatteringModel::Escape ? "escape" : "octaves", march.samples, march.octaves, march.attenuation, hits, (scene.extent.width / 3 + 1) * (scene.extent.height / 3), worstRadiance, peak, worstTransmittance);
  }
}

// The worst per-pixel differences between the GPU image and the CPU march of every cloud together: radiance in
// units of the single-cloud tolerance (0.005 + 1% of the CPU's), transmittance absolute.
struct Difference {
  double radiance = 0.0, transmittance = 0.0;
  int hits = 0;
};
Difference againstCpu(const HarnessResult& r, const HarnessScene& scene) {
  Difference d;
  for (uint32_t y = 0; y < scene.extent.height; ++y)
    for (uint32_t x = 0; x < scene.extent.width; ++x) {
      const CpuMarch cpu = r.cpuPixel(x, y, scene.extent, scene.quality);
      const glm::vec4 gpu = r.pixels[y * scene.extent.width + x];
      d.hits += cpu.samples > 0;
      d.transmittance = std::max(d.transmittance, std::abs(gpu.a - cpu.transmittance));
      for (int c = 0; c < 3; ++c)
        d.radiance = std::max(d.radiance, std::abs(gpu[c] - cpu.radiance[c]) / (0.005 + 0.01 * cpu.radiance[c]));
    }
  return d;
}

TEST_F(CloudRenderTest, InterpenetratingCloudsCompositeSampleBySample) {
  HarnessScene scene = baseScene();
  scene.extent = {48, 36};
  scene.scattering.extinction = 0.06;
  // A dark second cloud through the first, nearer the camera on one side, with another grid (another step
  // length): where the two mix, which is in front changes sample by sample.
  HarnessCloud second;
  second.scattering = scene.scattering;
  second.scattering.albedo = 0.3;
  second.grid = {12, 10, 12};
  second.boxMin = {-60.0, 860.0, -60.0};
  second.boxSize = {380.0, 260.0, 330.0};
  scene.more = {second};
  const HarnessResult together = shared().render(scene);
  expectSane(together, "cluster");
  const Difference cluster = againstCpu(together, scene);
  scene.clusters = false;
  const Difference apart = againstCpu(shared().render(scene), scene);
  std::printf("two interpenetrating clouds, %d pixels hit: marched together, worst radiance difference %.2f tolerances, "
              "transmittance %.4f; drawn one over the other %.2f, %.4f\n",
              cluster.hits, cluster.radiance, cluster.transmittance, apart.radiance, apart.transmittance);
  EXPECT_GT(cluster.hits, 200);
  EXPECT_LT(cluster.transmittance, 0.005);
  EXPECT_LT(cluster.radiance, 1.0) << "radiance within 0.005 + 1% of the CPU march of both, as a single cloud";
  EXPECT_GT(apart.radiance, 2.0) << "one box over the other is not the same image";
}

// A lump off the centre of a box that is not a cube: every turn and mirror of it looks different.
std::vector<float> lopsidedDensity(const GridSize& size) {
  std::vector<float> density(size.voxels());
  for (uint32_t z = 0; z < size.z; ++z)
    for (uint32_t y = 0; y < size.y; ++y)
      for (uint32_t x = 0; x < size.x; ++x) {
        const glm::dvec3 p = glm::dvec3((x + 0.5) / size.x, (y + 0.5) / size.y, (z + 0.5) / size.z);
        const glm::dvec3 big = p - glm::dvec3(0.4, 0.5, 0.45), small = p - glm::dvec3(0.78, 0.55, 0.25);
        density[size.index(x, y, z)] =
            static_cast<float>(std::exp(-glm::dot(big, big) / 0.03) + 0.8 * std::exp(-glm::dot(small, small) / 0.006));
      }
  return density;
}

// Every orientation of a cloud (quarter turns, mirrored or not), alone and in a cluster, lights and marches
// as the CPU reference turns it; each looks different from the unturned cloud.
TEST_F(CloudRenderTest, TurnedAndMirroredCloudsMatchTheCpu) {
  HarnessScene scene = baseScene();
  scene.grid = {18, 12, 10};
  scene.density = lopsidedDensity(scene.grid);
  scene.extent = {48, 36};
  scene.scattering.extinction = 0.06;
  scene.environment.sunAzimuthDegrees = 60.0f;
  scene.environment.sunElevationDegrees = 35.0f;
  const HarnessResult unturned = shared().render(scene);
  for (uint32_t orientation = 0; orientation < 8; ++orientation) {
    scene.orientation = orientation;
    scene.more.clear();
    const HarnessResult r = shared().render(scene);
    expectSane(r, "orientation " + std::to_string(orientation));
    double light = 0.0, changed = 0.0;
    for (std::size_t i = 0; i < r.light.size(); ++i) light = std::max(light, std::abs(r.light[i] - r.cpuLight[i]));
    for (std::size_t i = 0; i < r.pixels.size(); ++i) changed += std::abs(r.pixels[i].a - unturned.pixels[i].a);
    const Difference alone = againstCpu(r, scene);
    // The same turned cloud through another box, marched together with it.
    HarnessCloud second;
    second.scattering = scene.scattering;
    second.grid = {12, 10, 12};
    second.boxMin = {-60.0, 860.0, -60.0};
    second.boxSize = {380.0, 260.0, 330.0};
    second.density = lopsidedDensity(second.grid);
    second.orientation = 7 - orientation;
    scene.more = {second};
    const Difference cluster = againstCpu(shared().render(scene), scene);
    std::printf("orientation %u: light %.4f from the CPU, march %.2f tolerances (%d pixels), in a cluster %.2f; "
                "transmittance moved %.1f over the image from the unturned cloud\n",
                orientation, light, alone.radiance, alone.hits, cluster.radiance, changed);
    EXPECT_LT(light, 5e-3) << orientation;
    EXPECT_GT(alone.hits, 200) << orientation;
    EXPECT_LT(alone.transmittance, 0.005) << orientation;
    EXPECT_LT(alone.radiance, 1.0) << orientation;
    EXPECT_LT(cluster.transmittance, 0.005) << orientation;
    EXPECT_LT(cluster.radiance, 1.0) << orientation;
    if (orientation == 0) EXPECT_EQ(changed, 0.0) << "orientation 0 is the unturned cloud, bit for bit";
    else EXPECT_GT(changed, 5.0) << orientation << " looks different";
  }
}

TEST_F(CloudRenderTest, ExtremeExtinctionAndAlbedo) {
  for (double extinction : {0.0, 1e-6, 1.0, 1e4})
    for (double albedo : {0.0, 1.0}) {
      HarnessScene scene = baseScene();
      scene.scattering.extinction = extinction;
      scene.scattering.albedo = albedo;
      const std::string what = "extinction " + std::to_string(extinction) + " albedo " + std::to_string(albedo);
      const HarnessResult r = shared().render(scene);
      expectSane(r, what);
      const CpuMarch centre = expectMonotoneCentre(r, scene, what);
      const glm::vec4 gpu = r.pixels[(scene.extent.height / 2) * scene.extent.width + scene.extent.width / 2];
      if (extinction == 0.0) {
        EXPECT_EQ(gpu.a, 1.0f) << what;  // nothing to see
        EXPECT_EQ(gpu.r, 0.0f) << what;
      }
      if (extinction == 1e4) {
        EXPECT_EQ(gpu.a, 0.0f) << what;  // opaque
      }
      if (albedo == 0.0) {
        EXPECT_EQ(gpu.r, 0.0f) << what;  // black: absorbs everything
      }
      EXPECT_NEAR(gpu.a, centre.transmittance, 0.01) << what;
    }
}

TEST_F(CloudRenderTest, SunAtZenithHorizonBelowAlongEachAxisAndADiagonal) {
  const glm::vec2 suns[] = {{0, 90}, {0, 0}, {0, -30}, {90, 0}, {180, 0}, {270, 0}, {0, -90}, {45, 35.26f}};
  float litRadiance = 0.0f;
  for (const glm::vec2 sun : suns) {
    HarnessScene scene = baseScene();
    scene.environment.sunAzimuthDegrees = sun.x;
    scene.environment.sunElevationDegrees = sun.y;
    const std::string what = "sun " + std::to_string(sun.x) + "/" + std::to_string(sun.y);
    const HarnessResult r = shared().render(scene);
    expectSane(r, what);
    expectMonotoneCentre(r, scene, what);
    const glm::vec4 centre = r.pixels[(scene.extent.height / 2) * scene.extent.width + scene.extent.width / 2];
    if (sun.y == 90) litRadiance = centre.r;
    if (sun.y < -10) {
      // Below the horizon only the ambient light remains; without it, nothing.
      EXPECT_LT(centre.r, 0.2f * litRadiance) << what;
      HarnessScene dark = scene;
      dark.scattering.ambient = 0.0;
      const HarnessResult black = shared().render(dark);
      for (const glm::vec4& p : black.pixels) ASSERT_EQ(p.r + p.g + p.b, 0.0f) << what;
    }
  }
}

TEST_F(CloudRenderTest, OneStepAndManySteps) {
  for (unsigned steps : {1u, 4096u}) {
    HarnessScene scene = baseScene();
    scene.quality.maxSteps = steps;
    scene.quality.samplesPerVoxel = steps == 1 ? 1.0 : 64.0;
    const std::string what = "steps " + std::to_string(steps);
    const HarnessResult r = shared().render(scene);
    expectSane(r, what);
    const CpuMarch centre = expectMonotoneCentre(r, scene, what);
    EXPECT_LE(centre.samples, static_cast<int>(steps)) << what;
    // The GPU honours the same cap: its centre pixel matches the capped CPU march.
    const glm::vec4 gpu = r.pixels[(scene.extent.height / 2) * scene.extent.width + scene.extent.width / 2];
    EXPECT_NEAR(gpu.a, centre.transmittance, 0.005) << what;
  }
}

TEST_F(CloudRenderTest, CameraInsideOnAFaceAndFarAway) {
  struct Place {
    const char* name;
    glm::vec3 position;
  };
  const Place places[] = {{"inside", {0, 950, -25}}, {"on the front face", {0, 950, 150}}, {"100 km away", {0, 950, 100000}}};
  for (const Place& place : places) {
    HarnessScene scene = baseScene();
    scene.camera.position = place.position;
    const HarnessResult r = shared().render(scene);
    expectSane(r, place.name);
    const CpuMarch centre = expectMonotoneCentre(r, scene, place.name);
    const glm::vec4 gpu = r.pixels[(scene.extent.height / 2) * scene.extent.width + scene.extent.width / 2];
    EXPECT_NEAR(gpu.a, centre.transmittance, 0.01) << place.name;
    if (std::string(place.name) != "100 km away") {
      EXPECT_LT(gpu.a, 0.9f) << place.name << ": the cloud must be seen";
    }
  }
}

TEST_F(CloudRenderTest, OneVoxelAndFlatGrids) {
  for (const GridSize grid : {GridSize{1, 1, 1}, GridSize{256, 1, 256}}) {
    HarnessScene scene = baseScene();
    scene.grid = grid;
    scene.density.assign(grid.voxels(), 0.8f);
    const std::string what = "grid " + grid.text();
    const HarnessResult r = shared().render(scene);
    expectSane(r, what);
    expectMonotoneCentre(r, scene, what);
  }
}

}  // namespace
}  // namespace clouds
