// A compute -> fragment -> readback graph on the GPU with synchronization
// validation: the barriers the graph derives must satisfy the layer, and the
// pixels must come out as computed.
#include <gtest/gtest.h>

#include <cstring>

#include "engine/gpu/descriptors.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/sampler.h"
#include "engine/graph/render_graph.h"
#include "engine/graph/transient_pool.h"
#include "engine/gpu/core_shaders.h"
#include "engine/platform/frame_recorder.h"
#include "engine/platform/headless_target.h"
#include "tests/support/expect_throw.h"
#include "tests/support/gpu_test.h"
#include "tests/support/test_shaders.h"

namespace engine {
namespace {

class GraphExecutionTest : public testing::GpuTest {};

TEST_F(GraphExecutionTest, ComputeThenSampleThenReadback) {
  constexpr uint32_t kSize = 24;
  const Pipeline write = createComputePipeline(context(), {"write_image", tests::testShader("write_image.comp"), {8, 8, 1}, 4});
  GraphicsPipelineDesc desc;
  desc.name = "sample_image";
  desc.vertexSpirv = coreShader("fullscreen.vert");
  desc.fragmentSpirv = tests::testShader("sample_image.frag");
  desc.colorFormats = {HeadlessTarget::kFormat};
  // The shader's specialization constant was not given.
  testing_support::expectThrowContaining<std::logic_error>([&] { createGraphicsPipeline(context(), desc); },
                                                           "have ids {0} but 0 values were given");
  desc.constants = {3};
  const Pipeline sample = createGraphicsPipeline(context(), desc);
  const DeviceHandle<VkSampler> sampler = createSampler(context(), {VK_FILTER_NEAREST}, "nearest");
  HeadlessTarget target(context(), {kSize, kSize});
  TransientPool transients(context());
  FrameRecorder recorder(context());

  for (uint32_t frame = 0; frame < 3; ++frame) {
    RenderGraph graph;
    struct Data {
      ImageHandle image;
    };
    const ImageHandle field = graph.addPass<Data>(
        "write",
        [&](PassBuilder& b, Data& d) {
          d.image = b.write(b.createImage("field", ImageDesc::image2D(kSize, kSize, VK_FORMAT_R8G8B8A8_UNORM)),
                            Access::ComputeStorageWrite);
        },
        [&, frame](const PassResources& r, const Data& d, VkCommandBuffer cmd) {
          write.bind(cmd);
          DescriptorWriter(write).image(0, r.view(d.image)).push(cmd);
          write.push(cmd, frame);
          write.dispatch(cmd, kSize, kSize);
        }).image;
    const ImageHandle output = target.importOutput(graph);
    const ImageHandle drawn = graph.addPass<Data>(
        "sample",
        [&](PassBuilder& b, Data& d) {
          b.read(field, Access::FragmentSampled);
          d.image = b.colorAttachment(output, LoadOp::DontCare);
        },
        [&, field](const PassResources& r, const Data&, VkCommandBuffer cmd) {
          sample.bind(cmd);
          DescriptorWriter(sample).image(0, r.view(field), sampler.get()).push(cmd);
          vkCmdDraw(cmd, 3, 1, 0, 0);
        }).image;
    target.addOutputPass(graph, drawn);
    // A pass nobody needs: culled, so it never runs (it would fail: no pipeline bound).
    graph.addPass<Data>(
        "unused", [&](PassBuilder& b, Data& d) { d.image = b.write(b.createImage("waste", ImageDesc::image2D(4, 4, VK_FORMAT_R8G8B8A8_UNORM)), Access::ComputeStorageWrite); },
        [](const PassResources&, const Data&, VkCommandBuffer cmd) { vkCmdDispatch(cmd, 1, 1, 1); });

    VkCommandBuffer cmd = recorder.begin();
    graph.execute({context(), cmd, transients, &recorder.timer()});
    recorder.submit();
    recorder.finish();

    const Rgba8Image pixels = target.pixels();
    for (uint32_t y = 0; y < kSize; ++y)
      for (uint32_t x = 0; x < kSize; ++x) {
        const uint8_t* p = &pixels.pixels[(y * kSize + x) * 4];
        ASSERT_EQ(p[0], x) << x << "," << y;
        ASSERT_EQ(p[1], y) << x << "," << y;
        ASSERT_EQ(p[2], frame + 3) << x << "," << y;  // the specialization constant took effect
      }
    EXPECT_EQ(transients.imageCount(), 1u) << "the culled pass's image must not be allocated";
    EXPECT_EQ(recorder.lastTimings().size(), 3u);  // write, sample, readback
  }
}

}  // namespace
}  // namespace engine
