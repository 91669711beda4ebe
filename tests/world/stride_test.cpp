#include "world/stride.h"

#include <gtest/gtest.h>

namespace plume::world {
namespace {

// PlumeSnapshot.idl bounds the flow grid at 4096 values and the filaments at
// 8192; the schema allows 401 x 401 nodes and a million filaments.
TEST(Stride, LargestSchemaGridFitsTheSnapshotWithTheSmallestStride) {
  const std::size_t s = grid_stride_to_fit(401, 401, 4096);
  EXPECT_EQ(s, 7u);
  EXPECT_EQ(kept_with_stride(401, s), 58u);  // nodes 0, 7, ..., 399
  EXPECT_LE(kept_with_stride(401, s) * kept_with_stride(401, s), 4096u);
  EXPECT_GT(kept_with_stride(401, s - 1) * kept_with_stride(401, s - 1), 4096u);
}

TEST(Stride, GridThatFitsIsSentWhole) {
  EXPECT_EQ(grid_stride_to_fit(21, 21, 4096), 1u);
  EXPECT_EQ(grid_stride_to_fit(64, 64, 4096), 1u);
  EXPECT_EQ(grid_stride_to_fit(65, 64, 4096), 2u);
  EXPECT_EQ(grid_stride_to_fit(3, 401, 4096), 1u);  // 1203 values
}

TEST(Stride, FilamentsAreThinnedEvenlyToTheCap) {
  EXPECT_EQ(stride_to_fit(4000, 8192), 1u);
  EXPECT_EQ(stride_to_fit(8192, 8192), 1u);
  EXPECT_EQ(stride_to_fit(8193, 8192), 2u);
  EXPECT_EQ(kept_with_stride(8193, 2), 4097u);
  for (std::size_t n : {8193u, 20000u, 1000000u}) {
    const std::size_t s = stride_to_fit(n, 8192);
    EXPECT_LE(kept_with_stride(n, s), 8192u) << n;
    EXPECT_GT(kept_with_stride(n, s - 1), 8192u) << n;
  }
}

}  // namespace
}  // namespace plume::world
