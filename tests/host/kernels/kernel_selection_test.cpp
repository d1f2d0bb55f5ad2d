// VLP_KERNEL's names: what each picks, and one-line errors for the rest.
#include <gtest/gtest.h>

#include <string>

#include "vlp/common/error.h"
#include "vlp/kernels/kernel_selection.h"

namespace vlp::kernels {
namespace {

TEST(KernelSelection, AutoPicksTheBestAvailable) {
  const KernelSelection best = CpuHasAvx2() ? KernelSelection::kAvx2 : KernelSelection::kPortable;
  EXPECT_EQ(SelectKernelSet(nullptr), best);
  EXPECT_EQ(SelectKernelSet(""), best);
  EXPECT_EQ(SelectKernelSet("auto"), best);
}

TEST(KernelSelection, PortableCanAlwaysBeForced) {
  EXPECT_EQ(SelectKernelSet("portable"), KernelSelection::kPortable);
  EXPECT_STREQ(KernelSetName(KernelSelection::kPortable), "portable");
  EXPECT_STREQ(KernelSetName(KernelSelection::kAvx2), "avx2");
}

TEST(KernelSelection, Avx2OnlyWhereTheCpuHasIt) {
  if (CpuHasAvx2()) {
    EXPECT_EQ(SelectKernelSet("avx2"), KernelSelection::kAvx2);
  } else {
    EXPECT_THROW(SelectKernelSet("avx2"), Error);
  }
}

TEST(KernelSelection, UnknownNameIsAnErrorNamingTheVariable) {
  try {
    SelectKernelSet("sse9");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("VLP_KERNEL"), std::string::npos) << what;
    EXPECT_NE(what.find("sse9"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace vlp::kernels
