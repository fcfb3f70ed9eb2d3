// Compute through the render graph with readback, checked against the CPU;
// pipeline creation checks the shader against the C++ side.
#include <gtest/gtest.h>

#include <cstring>

#include "engine/gpu/buffer.h"
#include "engine/gpu/buffer_view.h"
#include "engine/gpu/descriptors.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/spirv_reflection.h"
#include "engine/gpu/transfer.h"
#include "engine/graph/render_graph.h"
#include "engine/graph/run_now.h"
#include "engine/graph/transient_pool.h"
#include "engine/platform/frame_recorder.h"
#include "tests/support/expect_throw.h"
#include "tests/support/gpu_test.h"
#include "tests/support/test_shaders.h"

namespace engine {
namespace {

struct FillPush {
  uint32_t count;
  uint32_t offset;
};

class ComputeTest : public testing::GpuTest {};

TEST(SpirvReflection, ReadsWorkgroupPushConstantsAndBindings) {
  const ShaderReflection fill = reflectSpirv(tests::testShader("fill_squares.comp"), "fill_squares");
  EXPECT_EQ(fill.stage, VK_SHADER_STAGE_COMPUTE_BIT);
  EXPECT_EQ(fill.localSize, (std::array<uint32_t, 3>{64, 1, 1}));
  EXPECT_EQ(fill.pushConstantSize, 8u);
  ASSERT_EQ(fill.bindings.size(), 1u);
  EXPECT_EQ(fill.bindings[0].type, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);

  const ShaderReflection image = reflectSpirv(tests::testShader("write_image.comp"), "write_image");
  EXPECT_EQ(image.localSize, (std::array<uint32_t, 3>{8, 8, 1}));
  EXPECT_EQ(image.bindings.at(0).type, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE);

  const ShaderReflection texels = reflectSpirv(tests::testShader("sum_texels.comp"), "sum_texels");
  EXPECT_EQ(texels.bindings.at(0).type, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER);
  EXPECT_EQ(texels.bindings.at(1).type, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);

  const ShaderReflection sample = reflectSpirv(tests::testShader("sample_image.frag"), "sample_image");
  EXPECT_EQ(sample.stage, VK_SHADER_STAGE_FRAGMENT_BIT);
  EXPECT_EQ(sample.bindings.at(0).type, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER);
  EXPECT_EQ(sample.specializationIds, std::vector<uint32_t>{0});
  EXPECT_TRUE(fill.specializationIds.empty());

  const std::vector<uint32_t> garbage = {1, 2, 3, 4, 5, 6};
  EXPECT_THROW(reflectSpirv(garbage, "garbage"), std::runtime_error);
}

TEST_F(ComputeTest, PipelineRejectsAWrongWorkgroupOrPushConstantSize) {
  testing_support::expectThrowContaining<std::logic_error>(
      [&] {
        createComputePipeline(context(), {"fill_squares", tests::testShader("fill_squares.comp"), {32, 1, 1}, 8});
      },
      "64x1x1");
  testing_support::expectThrowContaining<std::logic_error>(
      [&] {
        createComputePipeline(context(), {"fill_squares", tests::testShader("fill_squares.comp"), {64, 1, 1}, 16});
      },
      "8 bytes");
}

TEST_F(ComputeTest, GraphComputePassesReadBackWhatTheCpuComputes) {
  const Pipeline fill = createComputePipeline(context(), {"fill_squares", tests::testShader("fill_squares.comp"), {64, 1, 1}, 8});
  const Pipeline sum = createComputePipeline(context(), {"sum_rows", tests::testShader("sum_rows.comp"), {64, 1, 1}, 8});
  constexpr uint32_t kRows = 37, kWidth = 100, kCount = kRows * kWidth;  // not a multiple of the workgroup
  Buffer readback(context(), {kRows * sizeof(uint32_t), VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::HostReadback}, "sums");
  ResourceState readbackState;
  TransientPool transients(context());
  FrameRecorder recorder(context());

  for (uint32_t frame = 0; frame < 3; ++frame) {  // repeated frames reuse pooled transients
    RenderGraph graph;
    ImportedBuffer imported = importOf(readback, readbackState);
    imported.hasFinalAccess = true;
    imported.finalAccess = Access::HostRead;
    const BufferHandle out = graph.importBuffer("sums readback", imported);
    struct Data {
      BufferHandle values, sums, out;
    };
    const Data& filled = graph.addPass<Data>(
        "fill",
        [&](PassBuilder& b, Data& d) {
          d.values = b.write(b.createBuffer("values", {kCount * sizeof(uint32_t), 0}), Access::ComputeStorageWrite);
        },
        [&, frame](const PassResources& r, const Data& d, VkCommandBuffer cmd) {
          fill.bind(cmd);
          DescriptorWriter(fill).buffer(0, r.buffer(d.values)).push(cmd);
          fill.push(cmd, FillPush{kCount, frame});
          fill.dispatch(cmd, kCount);
        });
    const Data& summed = graph.addPass<Data>(
        "sum",
        [&](PassBuilder& b, Data& d) {
          d.values = b.read(filled.values, Access::ComputeStorageRead);
          d.sums = b.write(b.createBuffer("row sums", {kRows * sizeof(uint32_t), 0}), Access::ComputeStorageWrite);
        },
        [&](const PassResources& r, const Data& d, VkCommandBuffer cmd) {
          sum.bind(cmd);
          DescriptorWriter(sum).buffer(0, r.buffer(d.values)).buffer(1, r.buffer(d.sums)).push(cmd);
          sum.push(cmd, FillPush{kRows, kWidth});
          sum.dispatch(cmd, kRows);
        });
    graph.addPass<Data>(
        "copy",
        [&](PassBuilder& b, Data& d) {
          d.sums = b.read(summed.sums, Access::TransferSrc);
          d.out = b.write(out, Access::TransferDst);
        },
        [](const PassResources& r, const Data& d, VkCommandBuffer cmd) {
          const VkBufferCopy region{0, 0, r.size(d.sums)};
          vkCmdCopyBuffer(cmd, r.buffer(d.sums), r.buffer(d.out), 1, &region);
        });
    VkCommandBuffer cmd = recorder.begin();
    graph.execute({context(), cmd, transients, &recorder.timer()});
    recorder.submit();
    recorder.finish();

    std::vector<uint32_t> gpu(kRows);
    std::memcpy(gpu.data(), readback.mapped(), readback.size());
    for (uint32_t row = 0; row < kRows; ++row) {
      uint32_t expected = 0;
      for (uint32_t i = row * kWidth; i < (row + 1) * kWidth; ++i) expected += i * i + frame;
      ASSERT_EQ(gpu[row], expected) << "row " << row << " frame " << frame;
    }
    EXPECT_EQ(transients.bufferCount(), 2u);
    ASSERT_EQ(recorder.lastTimings().size(), 3u);  // one timestamp pair per pass
    EXPECT_EQ(recorder.lastTimings()[0].name, "fill");
    EXPECT_EQ(recorder.lastTimings()[1].name, "sum");
  }
}

TEST_F(ComputeTest, UploadAndReadBackABuffer) {
  std::vector<uint32_t> values(1000);
  for (uint32_t i = 0; i < values.size(); ++i) values[i] = i * 2654435761u;
  Buffer buffer(context(), {values.size() * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT},
                "roundtrip");
  uploadToBuffer(context(), buffer, std::as_bytes(std::span(values)));
  const std::vector<std::byte> back = readBuffer(context(), buffer);
  ASSERT_EQ(back.size(), values.size() * 4);
  EXPECT_EQ(std::memcmp(back.data(), values.data(), back.size()), 0);
}

// A pass reading a buffer through a uvec4 texel view (Access::ComputeSampled),
// the view starting one row in: the sums are those of the rows after the first.
TEST_F(ComputeTest, TexelBufferViewsReadTheirRangeOfTheBuffer) {
  constexpr uint32_t kRows = 9, kTexelsPerRow = 3, kRowValues = kTexelsPerRow * 4;
  std::vector<uint32_t> values((kRows + 1) * kRowValues);
  for (uint32_t i = 0; i < values.size(); ++i) values[i] = i * 7u + 3u;
  const Buffer source = createStorageBuffer(context(), std::as_bytes(std::span(values)), "texel values");
  const auto view =
      createBufferView(context(), source, VK_FORMAT_R32G32B32A32_UINT, "values from row 1", kRowValues * sizeof(uint32_t));
  const std::vector<uint32_t> zeros(kRows);
  const Buffer sums = createStorageBuffer(context(), std::as_bytes(std::span(zeros)), "texel sums");
  ResourceState sourceState, sumsState;
  const Pipeline sum = createComputePipeline(context(), {"sum_texels", tests::testShader("sum_texels.comp"), {64, 1, 1}, 8});
  runGraphNow(context(), [&](RenderGraph& graph) {
    struct Data {
      BufferHandle values, sums;
    };
    const BufferHandle in = graph.importBuffer("texel values", importOf(source, sourceState));
    const BufferHandle out = graph.importBuffer("texel sums", importOf(sums, sumsState));
    graph.addPass<Data>(
        "sum texels",
        [&](PassBuilder& b, Data& d) {
          d.values = b.read(in, Access::ComputeSampled);
          d.sums = b.write(out, Access::ComputeStorageWrite);
        },
        [&](const PassResources& r, const Data& d, VkCommandBuffer cmd) {
          sum.bind(cmd);
          DescriptorWriter(sum).texelBuffer(0, view.get()).buffer(1, r.buffer(d.sums)).push(cmd);
          sum.push(cmd, FillPush{kRows, kTexelsPerRow});
          sum.dispatch(cmd, kRows);
        });
  });
  const std::vector<uint32_t> gpu = readBufferAs<uint32_t>(context(), sums);
  for (uint32_t row = 0; row < kRows; ++row) {
    uint32_t expected = 0;
    for (uint32_t i = (row + 1) * kRowValues; i < (row + 2) * kRowValues; ++i) expected += values[i];
    EXPECT_EQ(gpu[row], expected) << "row " << row;
  }
  // A texel binding takes a view, not a buffer, and the other way round.
  testing_support::expectThrowContaining<std::logic_error>(
      [&] { DescriptorWriter(sum).buffer(0, source.get()); }, "binding 0 is not a buffer");
  testing_support::expectThrowContaining<std::logic_error>(
      [&] { DescriptorWriter(sum).texelBuffer(1, view.get()); }, "binding 1 is not a texel buffer");
  testing_support::expectThrowContaining<std::logic_error>(
      [&] { DescriptorWriter(sum).texelBuffer(0, VK_NULL_HANDLE); }, "binding 0 got a null buffer view");
}

TEST_F(ComputeTest, BufferViewsRejectBuffersAndRangesTheyCannotView) {
  const Buffer plain(context(), {256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT}, "plain storage");
  testing_support::expectThrowContaining<std::runtime_error>(
      [&] { createBufferView(context(), plain, VK_FORMAT_R32_UINT, "view"); }, "'plain storage': the buffer was not created with texel-buffer usage");
  const std::vector<uint32_t> zeros(64);
  const Buffer texels = createStorageBuffer(context(), std::as_bytes(std::span(zeros)), "texels");
  testing_support::expectThrowContaining<std::runtime_error>(
      [&] { createBufferView(context(), texels, VK_FORMAT_R32_UINT, "view", 2); }, "offset 2 is not a multiple of");
  testing_support::expectThrowContaining<std::runtime_error>(
      [&] { createBufferView(context(), texels, VK_FORMAT_R32_UINT, "view", 256); }, "past the end");
  // 256 bytes: ranges must be whole texels inside them.
  for (const VkDeviceSize range : {VkDeviceSize{0}, VkDeviceSize{6}, VkDeviceSize{260}})
    testing_support::expectThrowContaining<std::runtime_error>(
        [&] { createBufferView(context(), texels, VK_FORMAT_R32_UINT, "view", 0, range); },
        "range " + std::to_string(range) + " from offset 0 is not a whole, non-zero number of 4-byte texels");
  const std::vector<uint32_t> tail(66);  // 264 bytes: 8 past offset 256, half a uvec4 texel
  const Buffer shortTail = createStorageBuffer(context(), tail, "short tail");
  testing_support::expectThrowContaining<std::runtime_error>(
      [&] { createBufferView(context(), shortTail, VK_FORMAT_R32G32B32A32_UINT, "view", 256); }, "less than one texel");
  testing_support::expectThrowContaining<std::runtime_error>(
      [&] { createBufferView(context(), texels, VK_FORMAT_D32_SFLOAT, "view"); }, "cannot use format");
}

}  // namespace
}  // namespace engine
