// Render graph: order, culling, lifetimes and transient slots (no GPU).
#include <gtest/gtest.h>

#include "tests/graph/graph_test_util.h"

namespace engine {
namespace {

using testing::colorDesc;
using testing::culledPassNames;
using testing::FakeImport;
using testing::keptPassNames;

struct Out {
  ImageHandle image;
};

// Adds a compute pass that writes a new transient image and returns it.
ImageHandle produce(RenderGraph& graph, const std::string& name, ImageDesc desc = colorDesc()) {
  return graph.addPass<Out>(
      name, [&](PassBuilder& b, Out& out) { out.image = b.write(b.createImage(name + ".out", desc), Access::ComputeStorageWrite); },
      [](const PassResources&, const Out&, VkCommandBuffer) {}).image;
}

// Adds a fragment pass that samples `input` and writes a new transient.
ImageHandle consume(RenderGraph& graph, const std::string& name, ImageHandle input) {
  return graph.addPass<Out>(
      name,
      [&](PassBuilder& b, Out& out) {
        b.read(input, Access::FragmentSampled);
        out.image = b.colorAttachment(b.createImage(name + ".out", colorDesc()), LoadOp::DontCare);
      },
      [](const PassResources&, const Out&, VkCommandBuffer) {}).image;
}

void sink(RenderGraph& graph, const std::string& name, ImageHandle input) {
  graph.addPass<NoPassData>(
      name,
      [&](PassBuilder& b, NoPassData&) {
        b.read(input, Access::TransferSrc);
        b.sideEffect();
      },
      [](const PassResources&, const NoPassData&, VkCommandBuffer) {});
}

TEST(RenderGraph, KeepsDeclarationOrderOfNeededPasses) {
  RenderGraph graph;
  const ImageHandle a = produce(graph, "a");
  const ImageHandle b = consume(graph, "b", a);
  const ImageHandle c = consume(graph, "c", b);
  sink(graph, "sink", c);
  EXPECT_EQ(keptPassNames(graph), (std::vector<std::string>{"a", "b", "c", "sink"}));
  EXPECT_TRUE(culledPassNames(graph).empty());
}

TEST(RenderGraph, CullsPassesWhoseOutputsNobodyReads) {
  RenderGraph graph;
  const ImageHandle used = produce(graph, "used");
  const ImageHandle unusedRoot = produce(graph, "unused_root");
  consume(graph, "unused_leaf", unusedRoot);  // reads unused_root, but nobody reads it
  sink(graph, "sink", used);
  EXPECT_EQ(keptPassNames(graph), (std::vector<std::string>{"used", "sink"}));
  EXPECT_EQ(culledPassNames(graph), (std::vector<std::string>{"unused_root", "unused_leaf"}));
  // A culled pass's transients are never allocated.
  const CompiledGraph& compiled = graph.compile();
  EXPECT_EQ(compiled.transientSlots.size(), 1u);
}

TEST(RenderGraph, NothingNeededMeansEverythingCulled) {
  RenderGraph graph;
  consume(graph, "b", produce(graph, "a"));
  EXPECT_TRUE(keptPassNames(graph).empty());
}

TEST(RenderGraph, SideEffectPassesAreKept) {
  RenderGraph graph;
  graph.addPass<NoPassData>(
      "upload_stats", [](PassBuilder& b, NoPassData&) { b.sideEffect(); },
      [](const PassResources&, const NoPassData&, VkCommandBuffer) {});
  EXPECT_EQ(keptPassNames(graph), (std::vector<std::string>{"upload_stats"}));
}

TEST(RenderGraph, WritesToImportedResourcesAreKeptWithTheirInputs) {
  RenderGraph graph;
  FakeImport state;
  const ImageHandle history = graph.importImage("history", state.image());
  const ImageHandle input = produce(graph, "input");
  graph.addPass<Out>(
      "accumulate",
      [&](PassBuilder& b, Out& out) {
        b.read(input, Access::ComputeSampled);
        out.image = b.write(history, Access::ComputeStorageReadWrite);
      },
      [](const PassResources&, const Out&, VkCommandBuffer) {});
  EXPECT_EQ(keptPassNames(graph), (std::vector<std::string>{"input", "accumulate"}));
}

TEST(RenderGraph, ClearingWriteCutsTheDependencyOnThePreviousVersion) {
  RenderGraph graph;
  const ImageHandle first = produce(graph, "first");
  const ImageHandle cleared = graph.addPass<Out>(
      "clear", [&](PassBuilder& b, Out& out) { out.image = b.colorAttachment(first, LoadOp::Clear); },
      [](const PassResources&, const Out&, VkCommandBuffer) {}).image;
  sink(graph, "sink", cleared);
  EXPECT_EQ(keptPassNames(graph), (std::vector<std::string>{"clear", "sink"}));
  EXPECT_EQ(culledPassNames(graph), (std::vector<std::string>{"first"}));
}

TEST(RenderGraph, LoadingWriteKeepsThePreviousVersion) {
  RenderGraph graph;
  const ImageHandle first = produce(graph, "first");
  const ImageHandle blended = graph.addPass<Out>(
      "blend", [&](PassBuilder& b, Out& out) { out.image = b.colorAttachment(first, LoadOp::Load); },
      [](const PassResources&, const Out&, VkCommandBuffer) {}).image;
  sink(graph, "sink", blended);
  EXPECT_EQ(keptPassNames(graph), (std::vector<std::string>{"first", "blend", "sink"}));
}

TEST(RenderGraph, LifetimesSpanFirstToLastUse) {
  RenderGraph graph;
  const ImageHandle a = produce(graph, "a");
  const ImageHandle b = consume(graph, "b", a);
  const ImageHandle c = consume(graph, "c", b);
  sink(graph, "sink", c);
  const CompiledGraph& compiled = graph.compile();
  EXPECT_EQ(compiled.lifetimes[a.index].first, 0u);
  EXPECT_EQ(compiled.lifetimes[a.index].last, 1u);
  EXPECT_EQ(compiled.lifetimes[c.index].first, 2u);
  EXPECT_EQ(compiled.lifetimes[c.index].last, 3u);
}

TEST(RenderGraph, TransientsWithDisjointLifetimesShareASlot) {
  RenderGraph graph;
  const ImageHandle a = produce(graph, "a");     // live in passes 0-1
  const ImageHandle b = consume(graph, "b", a);  // live 1-2
  const ImageHandle c = consume(graph, "c", b);  // live 2-3: a is dead by then
  sink(graph, "sink", c);
  const CompiledGraph& compiled = graph.compile();
  EXPECT_EQ(compiled.slots[a.index], compiled.slots[c.index]);
  EXPECT_NE(compiled.slots[a.index], compiled.slots[b.index]);
  EXPECT_NE(compiled.slots[b.index], compiled.slots[c.index]);
  EXPECT_EQ(compiled.transientSlots.size(), 2u);
  // The shared slot's image serves both tenants' accesses.
  EXPECT_EQ(compiled.transientSlots[compiled.slots[c.index]].imageDesc.usage,
            VkImageUsageFlags{VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                              VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
}

TEST(RenderGraph, TransientsOfDifferentShapeNeverShare) {
  RenderGraph graph;
  const ImageHandle a = produce(graph, "a", colorDesc(64));
  sink(graph, "sink_a", a);
  const ImageHandle b = produce(graph, "b", colorDesc(32));
  sink(graph, "sink_b", b);
  const CompiledGraph& compiled = graph.compile();
  EXPECT_NE(compiled.slots[a.index], compiled.slots[b.index]);
}

TEST(RenderGraph, TransientUsageIsTheUnionOfItsAccesses) {
  RenderGraph graph;
  const ImageHandle a = produce(graph, "a");
  sink(graph, "sink", consume(graph, "b", a));
  const CompiledGraph& compiled = graph.compile();
  EXPECT_EQ(compiled.transientSlots[compiled.slots[a.index]].imageDesc.usage,
            VkImageUsageFlags{VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT});
}

TEST(RenderGraph, DotOutputNamesPassesAndMarksCulledOnes) {
  RenderGraph graph;
  sink(graph, "sink", produce(graph, "kept"));
  produce(graph, "dropped");
  const std::string dot = graph.toDot();
  EXPECT_NE(dot.find("label=\"kept\""), std::string::npos);
  EXPECT_NE(dot.find("label=\"dropped\", style=dashed"), std::string::npos);
}

TEST(AccessTable, EntriesFollowTheEnumOrder) {
  const char* expected[kAccessCount] = {"ComputeStorageRead", "ComputeStorageWrite", "ComputeStorageReadWrite",
                                        "ComputeSampled",     "FragmentSampled",     "FragmentStorageRead",
                                        "ColorAttachment",    "DepthAttachment",     "DepthAttachmentRead",
                                        "TransferSrc",        "TransferDst",         "Present",
                                        "HostRead",           "ComputeSampledStorageWrite",
                                        "ColorAttachmentByPass", "VertexSampled", "ComputeSampledStorageReadWrite"};
  for (uint32_t i = 0; i < kAccessCount; ++i) EXPECT_STREQ(accessInfo(static_cast<Access>(i)).name, expected[i]);
}

}  // namespace
}  // namespace engine
