// The policy checks of kernel_policies.h: the real kernels pass, and a
// kernel missing a function, with another signature or a non-constant
// RunsRows, is caught (by the trait the banks static_assert).
#include <gtest/gtest.h>

#include "vlp/demod/kernel_policies.h"
#include "vlp/demod/kernel_set.h"

namespace vlp::demod {
namespace {

using namespace policy_detail;

// The portable resonate-rotate kernel minus pieces.
struct NoAddRuns {
  static void Run(const int32_t (*)[kChannels], uint32_t, const int32_t*, int32_t*, int32_t*, size_t) {}
  static constexpr bool RunsRows(int) { return true; }
  static void RunRows(const int16_t*, size_t, int, uint32_t, const int32_t*, int32_t*, int32_t*, size_t) {}
};
struct RuntimeRunsRows : NoAddRuns {
  static bool RunsRows(int) { return true; }  // not constexpr
};
struct RunTakesInt16 {
  static void Run(const int16_t*, uint32_t) {}
};
// A front end whose Accumulate returns nothing.
struct VoidAccumulate {
  static void Accumulate(const AdcFrame*, size_t, int16_t, int16_t, ChannelStats*) {}
  static uint32_t SplitAndAccumulate(const AdcFrame*, size_t, int16_t*, size_t, int16_t, int16_t, ChannelStats*) {
    return 0;
  }
  static void TaperRows(int16_t*, size_t, const int32_t*, size_t) {}
};
// A mix kernel without a Reference table.
struct NoReference {
  static DotPair Mix(const int16_t*, const int16_t*, const int16_t*, size_t) { return {}; }
};

TEST(KernelPolicies, PortableKernelsMeetEveryRequirement) {
  EXPECT_TRUE((HasReference<PortableMixKernel, kIqChunkFrames>::value));
  EXPECT_TRUE((HasMix<PortableMixKernel, kIqChunkFrames>::value));
  EXPECT_TRUE((HasMixEmitters<PortableMixKernel, kIqChunkFrames>::value));
  EXPECT_TRUE(HasRun<PortableResonateRotateKernel>::value);
  EXPECT_TRUE(HasConstantRunsRows<PortableResonateRotateKernel>::value);
  EXPECT_TRUE(HasRunRows<PortableResonateRotateKernel>::value);
  EXPECT_TRUE(HasAddRuns<PortableResonateRotateKernel>::value);
  EXPECT_TRUE(HasAccumulate<PortableFrontEnd>::value);
  EXPECT_TRUE(HasSplitAndAccumulate<PortableFrontEnd>::value);
  EXPECT_TRUE(HasTaperRows<PortableFrontEnd>::value);
}

TEST(KernelPolicies, MissingOrWrongFunctionsAreDetected) {
  EXPECT_TRUE(HasRun<NoAddRuns>::value);
  EXPECT_FALSE(HasAddRuns<NoAddRuns>::value);
  EXPECT_FALSE(HasConstantRunsRows<RuntimeRunsRows>::value);
  EXPECT_FALSE(HasRun<RunTakesInt16>::value);
  EXPECT_FALSE(HasAccumulate<VoidAccumulate>::value);
  EXPECT_TRUE(HasSplitAndAccumulate<VoidAccumulate>::value);
  EXPECT_FALSE((HasReference<NoReference, kIqChunkFrames>::value));
  EXPECT_FALSE((HasMixEmitters<NoReference, kIqChunkFrames>::value));
}

TEST(KernelSet, BanksFollowTheSet) {
  using Set = PortableKernelSet;
  EXPECT_TRUE((std::is_same_v<IqBankFor<Set>, IqDemodulatorBank>));
  EXPECT_TRUE((std::is_same_v<GoertzelBankFor<Set>, GoertzelBank>));
}

}  // namespace
}  // namespace vlp::demod
