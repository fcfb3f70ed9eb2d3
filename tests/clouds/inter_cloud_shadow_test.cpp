// Clouds shadowing each other: a cloud's light, swept through the sunlit
// map of the clouds above it, matches the CPU sweep given the same map; the
// ground under stacked clouds takes each cloud's own share once; a cloud in
// another's shadow is darker and only it changes.
#include <span>
#include <vector>

#include "engine/gpu/transfer.h"
#include "engine/graph/run_now.h"
#include "modules/clouds/light/cloud_light.h"
#include "modules/clouds/render/cloud_instance.h"
#include "modules/clouds/render/cloud_shadow_map.h"
#include "modules/clouds/render/static_density.h"
#include "tests/clouds/cloud_shadow_fixture.h"

namespace clouds::testing {
namespace {

// Three clouds stacked along the sun: each light casts only its own share (its light volume's second channel), so
// the ground under all three takes the product of the three shares, each counted once, with inter-cloud shadows or
// without; the lower two lights then read the shadow of those above them.
TEST_F(CloudShadowTest, UnderStackedCloudsTheGroundCountsEachCloudOnce) {
  const auto [upper, middle] = stack(-1500.0f);
  const vkclouds::CloudDesc lower = alongTheSun(middle, -900.0);  // 900 m below the middle one, away from the sun
  const CpuLight cpu[3] = {cpuLight(upper, kSun), cpuLight(middle, kSun), cpuLight(lower, kSun)};
  for (bool interCloud : {true, false}) {
    makeContext(interCloud);
    add(upper);
    add(middle);
    add(lower);
    const Shadow shadow = frame(0.0, viewWithSun(kSun, {0.0f, 0.4f, -1.0f}));  // all in view (a culled cloud never lit casts none)
    EXPECT_EQ(clouds_->lastFrameStats().shadowedLights, interCloud ? 2u : 0u) << "the lower two read the shadow above them";
    double worst = 0.0, sum = 0.0;
    int underAll = 0;
    for (uint32_t j = 0; j < shadow.size; ++j)
      for (uint32_t i = 0; i < shadow.size; ++i) {
        const glm::dvec3 p = texelPoint(shadow.worldToMap, i, j, shadow.size);
        double expected = 1.0;
        bool all = true;
        for (const CpuLight& c : cpu) {
          const double share = c.groundSide(p, kSun).value_or(1.0);
          expected *= share;
          all = all && share < 0.9;
        }
        const double error = std::abs(shadow.values[j * shadow.size + i] - expected);
        worst = std::max(worst, error);
        sum += error;
        underAll += all;
      }
    const double mean = sum / (shadow.size * shadow.size);
    std::printf("inter-cloud shadows %s: %d texels under all three clouds, mean difference from the CPU %.5f, worst %.4f\n",
                interCloud ? "on" : "off", underAll, mean, worst);
    EXPECT_GT(underAll, 20) << "the shadows overlap";
    EXPECT_LT(mean, 1e-3);
    EXPECT_LT(worst, 0.01);
  }
}

// A 2D R32F image of `values` (size x size, row by row), sampled as the sweep's sunlit map.
struct SunlitImage {
  SunlitImage(engine::GpuContext& context, uint32_t texels, const std::vector<float>& texelValues)
      : size(texels),
        values(texelValues),
        image(context, engine::ImageDesc::image2D(texels, texels, VK_FORMAT_R32_SFLOAT, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT),
              "test sunlit map") {
    engine::uploadToImage(context, image, std::as_bytes(std::span(values)), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    state.layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
  }
  // Bilinear with clamp-to-edge at (u, v) in [0, 1]^2, as the sweep's sampler reads it.
  double sample(glm::dvec2 uv) const {
    const glm::dvec2 p = glm::clamp(uv * double(size) - 0.5, glm::dvec2(0.0), glm::dvec2(size - 1.0));
    const glm::ivec2 base = glm::min(glm::ivec2(glm::floor(p)), glm::ivec2(size - 2));
    const glm::dvec2 f = p - glm::dvec2(base);
    auto at = [&](int x, int y) { return double(values[y * size + x]); };
    return glm::mix(glm::mix(at(base.x, base.y), at(base.x + 1, base.y), f.x),
                    glm::mix(at(base.x, base.y + 1), at(base.x + 1, base.y + 1), f.x), f.y);
  }
  uint32_t size;
  std::vector<float> values;
  engine::Image image;
  engine::ResourceState state;
};

// The light entering the box from a sunlit map: the GPU sweep of a cloud given a map of soft stripes matches the
// CPU sweep given the same map (sampled as the sampler does), and its own share is the light without the map.
TEST_F(CloudShadowTest, TheSweepTakesTheSunlitMapWhereLightEntersTheBox) {
  const vkclouds::CloudDesc cloud = staticBlob();
  const CpuLight own = cpuLight(cloud, kSun);
  const uint32_t texels = 24;
  std::vector<float> stripes(texels * texels);
  for (uint32_t y = 0; y < texels; ++y)
    for (uint32_t x = 0; x < texels; ++x)
      stripes[y * texels + x] = static_cast<float>(0.65 + 0.3 * std::sin(0.7 * x + 0.3 * y));
  const SunlitImage map(context(), texels, stripes);
  const ShadowMapFrame frame = shadowMapFrame(own.boxMin + 0.5 * own.boxSize, kSun, 1500.0, texels);
  const CpuLight cpu = cpuLight(cloud, kSun, [&](const glm::dvec3& q) {
    return map.sample(glm::dvec2(frame.worldToMap * glm::dvec4(own.world(q), 1.0)));
  });

  CloudPipelines pipelines(context());
  const GridSize grid{kGrid, kGrid, kGrid};
  StaticDensity density(context(), grid, cloud.staticDensity.values, "test");
  CloudLight light(context(), pipelines.light, grid, {0.5, 0.0}, "test");
  engine::RenderGraph graph;
  engine::ResourceState mapState = map.state;
  const engine::ImageHandle mapHandle = graph.importImage("test sunlit map", engine::importOf(map.image, mapState));
  CloudLight::Inputs inputs;
  inputs.densityPairs = density.addPasses(graph).pairs;
  inputs.boxSize = own.boxSize;
  inputs.boxMin = own.boxMin;
  inputs.sunDirection = kSun;
  inputs.scattering = cpuScattering(cloud);
  inputs.sunlit = CloudLight::Sunlit{mapHandle, frame.worldToMap};
  light.addPasses(graph, inputs);
  engine::executeGraphNow(context(), graph);

  const std::vector<float> shadowed = light.read(), ownShare = light.read(CloudLight::LightChannel::OwnShare);
  ASSERT_EQ(shadowed.size(), cpu.light.size());
  double worst = 0.0, worstOwn = 0.0, darkened = 0.0;
  for (std::size_t i = 0; i < shadowed.size(); ++i) {
    worst = std::max(worst, std::abs(shadowed[i] - cpu.light[i]));
    worstOwn = std::max(worstOwn, std::abs(ownShare[i] - own.light[i]));
    darkened = std::max(darkened, own.light[i] - cpu.light[i]);
  }
  std::printf("sweep through a sunlit map: worst %.5f from the CPU (own share %.5f); the map takes up to %.2f\n", worst,
              worstOwn, darkened);
  EXPECT_GT(darkened, 0.1) << "the map darkens the light";
  EXPECT_LT(worst, 5e-3);
  EXPECT_LT(worstOwn, 5e-3);
}

// The lower cloud, in the upper one's shadow, is darker with inter-cloud shadows; the upper one is unchanged, bit for bit.
TEST_F(CloudShadowTest, InterCloudShadowsDarkenTheShadowedCloudOnly) {
  const vkclouds::View view = viewWithSun(kSun);
  const auto [upper, lower] = stack(-4000.0f);
  auto render = [&](bool interCloud, bool withUpper, bool withLower) {
    makeContext(interCloud);
    if (withUpper) add(upper);
    if (withLower) add(lower);
    frame(0.0, view);
    return engine::readImage(context(), images_->color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  };
  const std::vector<std::byte> sky = render(true, false, false), upperAlone = render(true, true, false),
                               lowerAlone = render(true, false, true);
  const std::vector<std::byte> on = render(true, true, true), off = render(false, true, true);
  auto luminance = [](const std::vector<std::byte>& image, std::size_t p) {
    return int(image[p * 4]) + int(image[p * 4 + 1]) + int(image[p * 4 + 2]);
  };
  auto covers = [&](const std::vector<std::byte>& alone, std::size_t p) { return luminance(alone, p) != luminance(sky, p); };
  int upperPixels = 0, lowerPixels = 0, brighter = 0;
  double darkening = 0.0, lowerOff = 0.0;  // sums of luminance over the lower cloud's pixels
  for (std::size_t p = 0; p < on.size() / 4; ++p) {
    const bool u = covers(upperAlone, p), l = covers(lowerAlone, p);
    if (u && !l) {
      ++upperPixels;
      for (int c = 0; c < 4; ++c) ASSERT_EQ(on[p * 4 + c], off[p * 4 + c]) << "pixel " << p << ": the upper cloud changed";
    } else if (l && !u) {
      ++lowerPixels;
      darkening += luminance(off, p) - luminance(on, p);
      lowerOff += luminance(off, p);
      brighter += luminance(on, p) > luminance(off, p);
    }
  }
  std::printf("upper cloud %d pixels (unchanged), lower cloud %d pixels: %.0f%% darker with inter-cloud shadows\n",
              upperPixels, lowerPixels, 100.0 * darkening / std::max(1.0, lowerOff));
  EXPECT_GT(upperPixels, 20);
  EXPECT_GT(lowerPixels, 20);
  EXPECT_EQ(brighter, 0) << "a shadow only takes light away";
  EXPECT_GT(darkening, 0.05 * lowerOff) << "the lower cloud is markedly darker";
}

}  // namespace
}  // namespace clouds::testing
