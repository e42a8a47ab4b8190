#include "tools/cluster_csv.h"

#include <gtest/gtest.h>

#include "physics/error.h"

namespace brownout::tools {
namespace {

const Eigen::Vector3f kGrey(0.5f, 0.5f, 0.5f);

TEST(ClusterCsv, ReadsRowsWithAndWithoutColour) {
  auto c = parse_cluster_csv("x,y,z,sigma,count,diameter\n1,2,3,4,5e10,1e-5\n\n", "c.csv", kGrey);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].position, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(c[0].sigma, 4);
  EXPECT_EQ(c[0].color, kGrey);
  c = parse_cluster_csv("diameter,count,sigma,z,y,x,r,g,b\r\n1e-5,1,2,3,4,5,1,0,0.25\r\n", "c.csv", kGrey);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].position, Eigen::Vector3d(5, 4, 3));
  EXPECT_EQ(c[0].color, Eigen::Vector3f(1, 0, 0.25f));
}

TEST(ClusterCsv, ErrorsNameFileLineRowAndColumn) {
  try {
    parse_cluster_csv("x,y,z,sigma,count,diameter\n1,2,3,4,5,1e-5\n1,2,3,0,5,1e-5\n", "c.csv", kGrey);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "c.csv:3: row 2: sigma: must be > 0 (got 0)");
  }
  EXPECT_THROW(parse_cluster_csv("x,y,z,sigma,count,diameter\n1,2,3,4,inf,1e-5\n", "c.csv", kGrey),
               InputError);
  EXPECT_THROW(parse_cluster_csv("x,y,z,sigma,count,diameter\n1,2,3,4,5,1e-5,7\n", "c.csv", kGrey),
               InputError);
  EXPECT_THROW(parse_cluster_csv("x,y,z,sigma,count,diameter,x\n", "c.csv", kGrey), InputError);
}

}  // namespace
}  // namespace brownout::tools
