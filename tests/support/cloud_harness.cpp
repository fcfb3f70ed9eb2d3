#include "tests/support/cloud_harness.h"

#include <cstring>
#include <memory>
#include <limits>

#include "engine/gpu/context.h"
#include "engine/gpu/transfer.h"
#include "engine/graph/run_now.h"
#include "engine/passes/readback_pass.h"
#include "modules/clouds/api/conversion.h"
#include "modules/clouds/render/cloud_orientation.h"
#include "samples/sky_scene/clouds_adapter.h"

namespace clouds::testing {

std::vector<float> blobDensity(const GridSize& size) {
  std::vector<float> density(size.voxels());
  for (uint32_t z = 0; z < size.z; ++z)
    for (uint32_t y = 0; y < size.y; ++y)
      for (uint32_t x = 0; x < size.x; ++x) {
        const glm::dvec3 p((x + 0.5) / size.x - 0.5, (y + 0.5) / size.y - 0.5, (z + 0.5) / size.z - 0.5);
        density[size.index(x, y, z)] = static_cast<float>(std::exp(-glm::dot(p, p) / 0.04));
      }
  return density;
}

CloudHarness::CloudHarness(engine::GpuContext& context) : context_(context), pipelines_(context), march_(context) {}

CpuMarch HarnessResult::cpuPixel(uint32_t x, uint32_t y, VkExtent2D extent, const CloudQuality& quality) const {
  const glm::dvec2 uv((x + 0.5) / extent.width, (y + 0.5) / extent.height);
  const glm::dmat4 inverse = glm::inverse(view.projection * view.view);
  const glm::dvec4 far = inverse * glm::dvec4(uv * 2.0 - 1.0, 0.0, 1.0);
  const glm::dvec4 near = inverse * glm::dvec4(uv * 2.0 - 1.0, 1.0, 1.0);
  const glm::dvec3 direction = glm::normalize(glm::dvec3(far) * near.w - glm::dvec3(near) * far.w);
  std::vector<const CpuCloud*> clouds = {&cpuCloud};
  for (const CpuCloud& cloud : moreCpuClouds) clouds.push_back(&cloud);
  return marchCloudsCpu(clouds, cpuSky, view.cameraPosition, direction, std::numeric_limits<double>::infinity(), quality, 0.0);
}

HarnessResult CloudHarness::render(const HarnessScene& scene) {
  HarnessResult result;
  const std::vector<float> density = scene.density.empty() ? blobDensity(scene.grid) : scene.density;
  engine::Environment environment = scene.environment;
  environment.fogDensity = 0.0f;
  result.view = api::toModule(sky_scene::viewOf(scene.camera, environment, scene.extent, 0));
  const shared::CloudViewUniforms uniformValues = viewUniformsOf(result.view);
  const engine::Buffer uniforms(context_, {sizeof(uniformValues), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, engine::MemoryUsage::HostUpload},
                                "harness view");
  std::memcpy(uniforms.mapped(), &uniformValues, sizeof(uniformValues));

  StaticDensity cloudDensity(context_, scene.grid, density, "harness");
  CloudLight light(context_, pipelines_.light, orientedGrid(scene.grid, scene.orientation), {scene.quality.lightScale, 0.0},
                   "harness");
  const engine::ImageDesc targetDesc =
      engine::ImageDesc::image2D(scene.extent.width, scene.extent.height, CloudMarchPass::kLowTargetFormat);
  engine::Buffer readback(context_, {engine::levelZeroBytes(targetDesc), VK_BUFFER_USAGE_TRANSFER_DST_BIT, engine::MemoryUsage::HostReadback}, "harness pixels");
  engine::ResourceState readbackState;
  engine::RenderGraph graph;

  const DensityFrame pairs = cloudDensity.addPasses(graph);
  CloudFrame cloud = cloudFrameOf(pairs, scene.boxMin, scene.boxSize, scene.grid, scene.orientation, scene.scattering);
  const glm::dvec3 sun = result.view.sunDirection;
  auto lightInputs = [&](const DensityFrame& frame, const glm::dvec3& boxSize, const Scattering& scattering, uint32_t orientation) {
    CloudLight::Inputs inputs{frame.pairs, 1.0f, false, boxSize, sun, scattering, 0.0};
    inputs.orientation = orientation;
    return inputs;
  };
  const CloudLight::Images images = light.addPasses(graph, lightInputs(pairs, scene.boxSize, scene.scattering, scene.orientation));
  cloud.light = images.light;
  cloud.skyOrders = images.sky;
  std::vector<CloudFrame> frames = {cloud};
  std::vector<std::unique_ptr<StaticDensity>> moreDensities;
  std::vector<std::unique_ptr<CloudLight>> moreLights;
  std::vector<std::vector<float>> moreValues;
  for (const HarnessCloud& more : scene.more) {
    moreValues.push_back(more.density.empty() ? blobDensity(more.grid) : more.density);
    moreDensities.push_back(std::make_unique<StaticDensity>(context_, more.grid, moreValues.back(), "harness more"));
    moreLights.push_back(std::make_unique<CloudLight>(context_, pipelines_.light, orientedGrid(more.grid, more.orientation),
                                                      LightSettings{scene.quality.lightScale, 0.0}, "harness more"));
    const DensityFrame morePairs = moreDensities.back()->addPasses(graph);
    CloudFrame frame = cloudFrameOf(morePairs, more.boxMin, more.boxSize, more.grid, more.orientation, more.scattering);
    const CloudLight::Images moreImages =
        moreLights.back()->addPasses(graph, lightInputs(morePairs, more.boxSize, more.scattering, more.orientation));
    frame.light = moreImages.light;
    frame.skyOrders = moreImages.sky;
    frames.push_back(frame);
  }
  ClusterBlocks clusterBlocks(context_, 4);

  struct Depth {
    engine::ImageHandle depth;
  };
  const engine::ImageHandle depth = graph.addPass<Depth>(
      "clear depth",
      [&](engine::PassBuilder& b, Depth& d) {
        d.depth = b.depthAttachment(
            b.createImage("depth", engine::ImageDesc::image2D(scene.extent.width, scene.extent.height, VK_FORMAT_D32_SFLOAT)),
            engine::LoadOp::Clear, 0.0f);
      },
      [](const engine::PassResources&, const Depth&, VkCommandBuffer) {}).depth;
  CloudQuality quality = scene.quality;
  quality.renderScale = 1.0;
  // The pass draws into RGBA16F, as in a frame; cleared to no cloud (0, 0, 0, 1).
  const engine::ImageHandle target = graph.createImage("harness target", targetDesc);
  const engine::ImageHandle drawn = march_.add(graph, {target, engine::LoadOp::Clear, depth}, frames, quality,
                                               uniforms.get(), result.view, scene.clusters ? &clusterBlocks : nullptr)
                                        .color;
  engine::addReadbackPass(graph, "harness readback", drawn, readback, readbackState);
  engine::executeGraphNow(context_, graph);

  const auto* halves = static_cast<const uint16_t*>(readback.mapped());
  result.pixels.resize(std::size_t{scene.extent.width} * scene.extent.height);
  for (std::size_t i = 0; i < result.pixels.size(); ++i)
    for (int c = 0; c < 4; ++c) result.pixels[i][c] = glm::unpackHalf1x16(halves[i * 4 + c]);
  result.light = light.read();

  result.cpuCloud = {scene.grid, density, light.size(), {}, scene.boxMin, scene.boxSize, scene.scattering, scene.orientation};
  result.cpuLight = lightVolumeCpu(density, scene.grid, light.size(), scene.boxSize, sun, scene.scattering, fullSun, scene.orientation);
  result.cpuCloud.light = result.cpuLight;
  result.cpuCloud.visibility =
      visibilityVolumeCpu(density, scene.grid, light.size(), scene.boxSize, scene.scattering.extinction, scene.orientation);
  result.cpuCloud.orders = firstLightOrdersCpu(density, scene.grid, light.size(), scene.boxSize, scene.scattering, result.cpuLight, scene.orientation);
  result.cpuCloud.skyOrders = firstLightSkyOrdersCpu(density, scene.grid, light.size(), scene.boxSize, scene.scattering,
                                                     result.cpuCloud.visibility, scene.orientation);
  result.cpuSky = {sun, result.view.sunRadiance, result.view.ambientRadiance};
  for (std::size_t i = 0; i < scene.more.size(); ++i) {
    const HarnessCloud& more = scene.more[i];
    const GridSize lightGrid = moreLights[i]->size();
    const std::vector<double> moreLight =
        lightVolumeCpu(moreValues[i], more.grid, lightGrid, more.boxSize, sun, more.scattering, fullSun, more.orientation);
    const std::vector<double> moreVisibility =
        visibilityVolumeCpu(moreValues[i], more.grid, lightGrid, more.boxSize, more.scattering.extinction, more.orientation);
    result.moreCpuClouds.push_back(
        {more.grid, moreValues[i], lightGrid, moreLight, more.boxMin, more.boxSize, more.scattering, more.orientation, moreVisibility,
         firstLightOrdersCpu(moreValues[i], more.grid, lightGrid, more.boxSize, more.scattering, moreLight, more.orientation),
         firstLightSkyOrdersCpu(moreValues[i], more.grid, lightGrid, more.boxSize, more.scattering, moreVisibility, more.orientation)});
  }
  return result;
}

}  // namespace clouds::testing
