#pragma once
// Base fixture for tests that run on the GPU (lavapipe in CI): one context
// per test suite with validation and synchronization validation on; any
// validation message during a test fails it.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "engine/gpu/context.h"

namespace engine::testing {

inline GpuContextOptions validatedContextOptions() {
  GpuContextOptions options;
  options.validation = true;
  return options;
}

class GpuTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { context_ = std::make_unique<GpuContext>(validatedContextOptions()); }
  static void TearDownTestSuite() { context_.reset(); }

  void SetUp() override { context().validationLog().clear(); }
  void TearDown() override {
    const ValidationLog& log = context().validationLog();
    std::string messages;
    for (const std::string& message : log.messages()) messages += message + "\n";
    EXPECT_EQ(log.messageCount(), 0u) << messages;
  }

  static GpuContext& context() { return *context_; }

 private:
  static inline std::unique_ptr<GpuContext> context_;
};

// A GPU fixture that also builds one `Shared` (kernels, a harness: anything
// constructed from the context) per suite, destroyed before the context.
template <typename Shared>
class GpuTestWith : public GpuTest {
 protected:
  static void SetUpTestSuite() {
    GpuTest::SetUpTestSuite();
    shared_ = std::make_unique<Shared>(context());
  }
  static void TearDownTestSuite() {
    shared_.reset();
    GpuTest::TearDownTestSuite();
  }
  static Shared& shared() { return *shared_; }

 private:
  static inline std::unique_ptr<Shared> shared_;
};

}  // namespace engine::testing
