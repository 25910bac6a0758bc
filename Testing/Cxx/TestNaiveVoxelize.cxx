#include "digTriangleSoup.h"
#include <gtest/gtest.h>
TEST(Naive, Diagonal) {
  dig::TriangleSoup soup;
  soup.Points = {{{5,0,0}},{{0,5,0}},{{0,0,5}}};
  soup.Triangles = {{{0,1,2}}};
  dig::VoxelSet v; dig::NaiveVoxelizer().Execute(soup, v);
  EXPECT_EQ(v.Size(), 21u);
}
