// Render graph: barriers and layout transitions derived from declared accesses (no GPU).
#include <gtest/gtest.h>

#include "tests/graph/graph_test_util.h"

namespace engine {
namespace {

using testing::barriersBefore;
using testing::colorDesc;
using testing::FakeImport;

struct Handles {
  ImageHandle image;
  BufferHandle buffer;
};

auto noop = [](const PassResources&, const Handles&, VkCommandBuffer) {};

TEST(GraphBarriers, ReadAfterComputeWriteOfAnImage) {
  RenderGraph graph;
  const ImageHandle field = graph.addPass<Handles>(
      "simulate", [](PassBuilder& b, Handles& h) { h.image = b.write(b.createImage("field", colorDesc()), Access::ComputeStorageWrite); },
      noop).image;
  graph.addPass<Handles>(
      "shade",
      [&](PassBuilder& b, Handles&) {
        b.read(field, Access::FragmentSampled);
        b.sideEffect();
      },
      noop);

  const auto& first = barriersBefore(graph, "simulate");
  ASSERT_EQ(first.size(), 1u);  // undefined -> general for the storage write
  EXPECT_EQ(first[0].oldLayout, VK_IMAGE_LAYOUT_UNDEFINED);
  EXPECT_EQ(first[0].newLayout, VK_IMAGE_LAYOUT_GENERAL);
  EXPECT_EQ(first[0].srcStages, 0u);

  const auto& raw = barriersBefore(graph, "shade");
  ASSERT_EQ(raw.size(), 1u);
  EXPECT_EQ(raw[0].resource, field.index);
  EXPECT_EQ(raw[0].srcStages, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
  EXPECT_EQ(raw[0].srcAccesses, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  EXPECT_EQ(raw[0].dstStages, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT);
  EXPECT_EQ(raw[0].dstAccesses, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  EXPECT_EQ(raw[0].oldLayout, VK_IMAGE_LAYOUT_GENERAL);
  EXPECT_EQ(raw[0].newLayout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
}

TEST(GraphBarriers, BufferReadAfterWriteThenNoBarrierForASecondReadInTheSameStage) {
  RenderGraph graph;
  const BufferHandle cells = graph.addPass<Handles>(
      "step", [](PassBuilder& b, Handles& h) { h.buffer = b.write(b.createBuffer("cells", {256, 0}), Access::ComputeStorageWrite); },
      noop).buffer;
  for (const char* name : {"count", "density"})
    graph.addPass<Handles>(
        name,
        [&](PassBuilder& b, Handles&) {
          b.read(cells, Access::ComputeStorageRead);
          b.sideEffect();
        },
        noop);
  EXPECT_TRUE(barriersBefore(graph, "step").empty());  // first use of a buffer: nothing to wait for
  const auto& raw = barriersBefore(graph, "count");
  ASSERT_EQ(raw.size(), 1u);
  EXPECT_FALSE(raw[0].image);
  EXPECT_EQ(raw[0].srcAccesses, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  EXPECT_EQ(raw[0].dstAccesses, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
  EXPECT_TRUE(barriersBefore(graph, "density").empty());
}

TEST(GraphBarriers, WriteAfterReadWaitsForTheReadersWithoutFlushing) {
  RenderGraph graph;
  FakeImport imported;
  imported.state.layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
  const ImageHandle history = graph.importImage("history", imported.image());
  graph.addPass<Handles>(
      "shade",
      [&](PassBuilder& b, Handles&) {
        b.read(history, Access::FragmentSampled);
        b.sideEffect();
      },
      noop);
  graph.addPass<Handles>(
      "update", [&](PassBuilder& b, Handles& h) { h.image = b.write(history, Access::ComputeStorageWrite); }, noop);

  EXPECT_TRUE(barriersBefore(graph, "shade").empty());  // already in the right layout, nothing pending
  const auto& war = barriersBefore(graph, "update");
  ASSERT_EQ(war.size(), 1u);
  EXPECT_EQ(war[0].srcStages, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT);
  EXPECT_EQ(war[0].srcAccesses, 0u);  // reads need no flush, only an execution dependency
  EXPECT_EQ(war[0].dstAccesses, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  EXPECT_EQ(war[0].oldLayout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  EXPECT_EQ(war[0].newLayout, VK_IMAGE_LAYOUT_GENERAL);
  // The import records where the frame left it for the next frame's graph.
  const ResourceState& final = graph.compile().finalStates[history.index];
  EXPECT_EQ(final.layout, VK_IMAGE_LAYOUT_GENERAL);
  EXPECT_EQ(final.writeStages, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
}

TEST(GraphBarriers, WriteAfterWriteFlushesThePreviousWrite) {
  RenderGraph graph;
  FakeImport imported;
  const BufferHandle state = graph.importBuffer("state", imported.buffer());
  const BufferHandle once = graph.addPass<Handles>(
      "step1", [&](PassBuilder& b, Handles& h) { h.buffer = b.write(state, Access::ComputeStorageReadWrite); }, noop).buffer;
  graph.addPass<Handles>("step2", [&](PassBuilder& b, Handles& h) { h.buffer = b.write(once, Access::ComputeStorageReadWrite); },
                         noop);
  const auto& waw = barriersBefore(graph, "step2");
  ASSERT_EQ(waw.size(), 1u);
  EXPECT_EQ(waw[0].srcAccesses, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  EXPECT_EQ(waw[0].dstAccesses, VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
}

TEST(GraphBarriers, LayoutTransitionsThroughAttachmentSampledAndPresent) {
  RenderGraph graph;
  FakeImport swapchain;
  swapchain.state.writeStages = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;  // the acquire semaphore's stage
  ImportedImage target = swapchain.image();
  target.hasFinalAccess = true;
  target.finalAccess = Access::Present;
  const ImageHandle backbuffer = graph.importImage("backbuffer", target);

  struct Color {
    ImageHandle hdr, depth;
  };
  const Color scene = graph.addPass<Color>(
      "terrain",
      [](PassBuilder& b, Color& c) {
        c.hdr = b.colorAttachment(b.createImage("hdr", colorDesc()), LoadOp::Clear);
        c.depth = b.depthAttachment(b.createImage("depth", ImageDesc::image2D(64, 64, VK_FORMAT_D32_SFLOAT)), LoadOp::Clear);
      },
      [](const PassResources&, const Color&, VkCommandBuffer) {});
  graph.addPass<Handles>(
      "tonemap",
      [&](PassBuilder& b, Handles& h) {
        b.read(scene.hdr, Access::FragmentSampled);
        h.image = b.colorAttachment(backbuffer, LoadOp::DontCare);
      },
      noop);

  const auto& first = barriersBefore(graph, "terrain");
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[0].newLayout, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  EXPECT_EQ(first[1].newLayout, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
  EXPECT_EQ(first[1].dstStages, VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT);

  const auto& tonemap = barriersBefore(graph, "tonemap");
  ASSERT_EQ(tonemap.size(), 2u);
  EXPECT_EQ(tonemap[0].oldLayout, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  EXPECT_EQ(tonemap[0].newLayout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  EXPECT_EQ(tonemap[0].srcAccesses, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  // The backbuffer's contents are discarded; the barrier chains to the acquire wait.
  EXPECT_EQ(tonemap[1].oldLayout, VK_IMAGE_LAYOUT_UNDEFINED);
  EXPECT_EQ(tonemap[1].srcStages, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT);

  const auto& final = graph.compile().finalBarriers;
  ASSERT_EQ(final.size(), 1u);
  EXPECT_EQ(final[0].resource, backbuffer.index);
  EXPECT_EQ(final[0].oldLayout, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  EXPECT_EQ(final[0].newLayout, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
}

TEST(GraphBarriers, ReadbackBufferEndsWithAHostBarrier) {
  RenderGraph graph;
  FakeImport imported;
  ImportedBuffer readback = imported.buffer();
  readback.hasFinalAccess = true;
  readback.finalAccess = Access::HostRead;
  const BufferHandle buffer = graph.importBuffer("readback", readback);
  graph.addPass<Handles>("copy", [&](PassBuilder& b, Handles& h) { h.buffer = b.write(buffer, Access::TransferDst); }, noop);
  const auto& final = graph.compile().finalBarriers;
  ASSERT_EQ(final.size(), 1u);
  EXPECT_EQ(final[0].srcAccesses, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  EXPECT_EQ(final[0].dstStages, VK_PIPELINE_STAGE_2_HOST_BIT);
  EXPECT_EQ(final[0].dstAccesses, VK_ACCESS_2_HOST_READ_BIT);
}

TEST(GraphBarriers, SlotReuseDiscardsThePreviousTenantAfterItsReaders) {
  RenderGraph graph;
  auto producePass = [&](const std::string& name) {
    return graph.addPass<Handles>(
        name, [&](PassBuilder& b, Handles& h) { h.image = b.write(b.createImage(name, colorDesc()), Access::ComputeStorageWrite); },
        noop).image;
  };
  auto readPass = [&](const std::string& name, ImageHandle input) {
    graph.addPass<Handles>(
        name,
        [&](PassBuilder& b, Handles&) {
          b.read(input, Access::FragmentSampled);
          b.sideEffect();
        },
        noop);
  };
  const ImageHandle first = producePass("first");
  readPass("read_first", first);
  const ImageHandle second = producePass("second");
  readPass("read_second", second);
  ASSERT_EQ(graph.compile().slots[first.index], graph.compile().slots[second.index]);
  const auto& reuse = barriersBefore(graph, "second");
  ASSERT_EQ(reuse.size(), 1u);
  EXPECT_EQ(reuse[0].oldLayout, VK_IMAGE_LAYOUT_UNDEFINED);
  EXPECT_EQ(reuse[0].newLayout, VK_IMAGE_LAYOUT_GENERAL);
  EXPECT_EQ(reuse[0].srcStages, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT);
}

}  // namespace
}  // namespace engine
