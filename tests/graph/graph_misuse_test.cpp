// Render graph: every misuse throws std::logic_error naming the pass and the resource.
#include <gtest/gtest.h>

#include <functional>

#include "tests/graph/graph_test_util.h"
#include "tests/support/expect_throw.h"

namespace engine {
namespace {

using testing::colorDesc;
using testing::FakeImport;

struct Handles {
  ImageHandle image;
  BufferHandle buffer;
};
auto noop = [](const PassResources&, const Handles&, VkCommandBuffer) {};

// Expects `f` to throw std::logic_error whose message contains every fragment.
void expectMisuse(const std::function<void()>& f, std::initializer_list<const char*> fragments) {
  const std::string message = testing_support::expectThrowContaining<std::logic_error>(f, "");
  for (const char* fragment : fragments)
    EXPECT_NE(message.find(fragment), std::string::npos) << "message '" << message << "' lacks '" << fragment << "'";
}

TEST(GraphMisuse, ReadingAResourceNobodyWrote) {
  RenderGraph graph;
  expectMisuse(
      [&] {
        graph.addPass<Handles>("shade", [](PassBuilder& b, Handles&) { b.read(b.createImage("ghost", colorDesc()), Access::FragmentSampled); },
                               noop);
      },
      {"'shade'", "'ghost'", "no pass has written"});
}

TEST(GraphMisuse, ReadWriteOfAnUnwrittenTransient) {
  RenderGraph graph;
  expectMisuse(
      [&] {
        graph.addPass<Handles>(
            "accumulate",
            [](PassBuilder& b, Handles& h) { h.image = b.write(b.createImage("sum", colorDesc()), Access::ComputeStorageReadWrite); }, noop);
      },
      {"'accumulate'", "'sum'", "no pass has written"});
}

TEST(GraphMisuse, WritingTwiceThroughTheSameHandleIsAStaleHandle) {
  RenderGraph graph;
  ImageHandle original;
  graph.addPass<Handles>(
      "first",
      [&](PassBuilder& b, Handles& h) {
        original = b.createImage("target", colorDesc());
        h.image = b.write(original, Access::ComputeStorageWrite);
      },
      noop);
  expectMisuse(
      [&] {
        graph.addPass<Handles>("second", [&](PassBuilder& b, Handles& h) { h.image = b.write(original, Access::ComputeStorageWrite); },
                               noop);
      },
      {"'second'", "'target'", "stale handle", "'first'"});
}

TEST(GraphMisuse, ReadingThroughAStaleHandle) {
  RenderGraph graph;
  FakeImport imported;
  const ImageHandle history = graph.importImage("history", imported.image());
  graph.addPass<Handles>("update", [&](PassBuilder& b, Handles& h) { h.image = b.write(history, Access::ComputeStorageWrite); },
                         noop);
  expectMisuse(
      [&] { graph.addPass<Handles>("late", [&](PassBuilder& b, Handles&) { b.read(history, Access::ComputeSampled); }, noop); },
      {"'late'", "'history'", "stale handle"});
}

TEST(GraphMisuse, UnknownAccessValue) {
  RenderGraph graph;
  FakeImport imported;
  const ImageHandle image = graph.importImage("image", imported.image());
  expectMisuse(
      [&] { graph.addPass<Handles>("odd", [&](PassBuilder& b, Handles&) { b.read(image, static_cast<Access>(200)); }, noop); },
      {"'odd'", "'image'", "unknown render-graph access value 200"});
}

TEST(GraphMisuse, AccessThatDoesNotApplyToTheResourceKind) {
  RenderGraph graph;
  FakeImport imported;
  const BufferHandle buffer = graph.importBuffer("cells", imported.buffer());
  expectMisuse(
      [&] { graph.addPass<Handles>("shade", [&](PassBuilder& b, Handles&) { b.read(buffer, Access::DepthAttachmentRead); }, noop); },
      {"'shade'", "'cells'", "DepthAttachmentRead does not apply to buffers"});
}

TEST(GraphMisuse, ReadOnlyAccessDeclaredAsAWriteAndTheReverse) {
  RenderGraph graph;
  FakeImport imported;
  const ImageHandle image = graph.importImage("image", imported.image());
  expectMisuse(
      [&] { graph.addPass<Handles>("w", [&](PassBuilder& b, Handles& h) { h.image = b.write(image, Access::FragmentSampled); }, noop); },
      {"'w'", "'image'", "only reads"});
  expectMisuse(
      [&] { graph.addPass<Handles>("r", [&](PassBuilder& b, Handles&) { b.read(image, Access::TransferDst); }, noop); },
      {"'r'", "'image'", "declare it with write()"});
}

TEST(GraphMisuse, AttachmentAccessOutsideTheAttachmentCalls) {
  RenderGraph graph;
  FakeImport imported;
  const ImageHandle image = graph.importImage("target", imported.image());
  expectMisuse(
      [&] { graph.addPass<Handles>("raw", [&](PassBuilder& b, Handles& h) { h.image = b.write(image, Access::ColorAttachment); }, noop); },
      {"'raw'", "'target'", "colorAttachment()"});
}

TEST(GraphMisuse, InvalidAndMismatchedHandles) {
  RenderGraph graph;
  expectMisuse([&] { graph.addPass<Handles>("p", [](PassBuilder& b, Handles&) { b.read(ImageHandle{}, Access::ComputeSampled); }, noop); },
               {"'p'", "invalid handle"});
  FakeImport imported;
  const BufferHandle buffer = graph.importBuffer("cells", imported.buffer());
  expectMisuse(
      [&] { graph.addPass<Handles>("q", [&](PassBuilder& b, Handles&) { b.read(ImageHandle{buffer.index, 0}, Access::ComputeSampled); }, noop); },
      {"'q'", "'cells'", "buffer handle was used as an image"});
}

TEST(GraphMisuse, DeclaringOneResourceTwiceInAPass) {
  RenderGraph graph;
  FakeImport imported;
  const ImageHandle image = graph.importImage("image", imported.image());
  expectMisuse(
      [&] {
        graph.addPass<Handles>(
            "twice",
            [&](PassBuilder& b, Handles&) {
              b.read(image, Access::ComputeSampled);
              b.read(image, Access::FragmentSampled);
            },
            noop);
      },
      {"'twice'", "'image'", "declared twice"});
}

TEST(GraphMisuse, ImportWithoutTheNeededUsage) {
  RenderGraph graph;
  FakeImport imported;
  const ImageHandle image = graph.importImage("sampled_only", imported.image(VK_IMAGE_USAGE_SAMPLED_BIT));
  expectMisuse(
      [&] { graph.addPass<Handles>("store", [&](PassBuilder& b, Handles& h) { h.image = b.write(image, Access::ComputeStorageWrite); }, noop); },
      {"'store'", "'sampled_only'", "lacks the usage"});
}

TEST(GraphMisuse, TexelReadsOfABufferNeedAnImportWithTexelUsage) {
  RenderGraph graph;
  FakeImport imported;
  const BufferHandle storageOnly = graph.importBuffer("storage_only", imported.buffer(VK_BUFFER_USAGE_STORAGE_BUFFER_BIT));
  expectMisuse(
      [&] { graph.addPass<Handles>("fetch", [&](PassBuilder& b, Handles&) { b.read(storageOnly, Access::ComputeSampled); }, noop); },
      {"'fetch'", "'storage_only'", "lacks the usage flags access ComputeSampled needs"});
  const Handles& written = graph.addPass<Handles>(
      "transient texels",
      [&](PassBuilder& b, Handles& h) { h.buffer = b.write(b.createBuffer("scratch", {256, 0}), Access::ComputeStorageWrite); },
      noop);
  expectMisuse(
      [&] {
        graph.addPass<Handles>("fetch scratch", [&](PassBuilder& b, Handles&) { b.read(written.buffer, Access::FragmentSampled); }, noop);
      },
      {"'fetch scratch'", "'scratch'", "needs an imported buffer"});
}

TEST(GraphMisuse, AttachmentsOfDifferentSizes) {
  RenderGraph graph;
  graph.addPass<Handles>(
      "raster",
      [](PassBuilder& b, Handles& h) {
        h.image = b.colorAttachment(b.createImage("color", colorDesc(64)), LoadOp::Clear);
        (void)b.depthAttachment(b.createImage("depth", ImageDesc::image2D(32, 32, VK_FORMAT_D32_SFLOAT)), LoadOp::Clear);
        b.sideEffect();
      },
      noop);
  expectMisuse([&] { graph.compile(); }, {"'raster'", "'depth'", "same extent"});
}

TEST(GraphMisuse, ImportingOneVulkanObjectTwice) {
  RenderGraph graph;
  FakeImport a, b;
  ImportedImage image = a.image();
  image.image = reinterpret_cast<VkImage>(uintptr_t{0x1234});
  graph.importImage("first", image);
  ImportedImage again = b.image();
  again.image = image.image;
  expectMisuse([&] { graph.importImage("second", again); }, {"'second'", "'first'", "same Vulkan image"});
}

TEST(GraphMisuse, ImportWithoutState) {
  RenderGraph graph;
  ImportedImage image;
  expectMisuse([&] { graph.importImage("orphan", image); }, {"'orphan'", "no state"});
}

}  // namespace
}  // namespace engine
