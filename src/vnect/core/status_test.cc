#include "vnect/core/status.h"

#include <gtest/gtest.h>

namespace vnect {
namespace {

StatusOr<int> ParsePositive(int x) {
  if (x <= 0) return InvalidArgumentError("x must be positive, got " + std::to_string(x));
  return x;
}

StatusOr<int> Doubled(int x) {
  VNECT_ASSIGN_OR_RETURN(int y, ParsePositive(x));
  return 2 * y;
}

TEST(Status, DefaultIsOk) {
  EXPECT_TRUE(Status().ok());
  EXPECT_EQ(Status().ToString(), "OK");
}

TEST(Status, ToStringNamesCodeAndMessage) {
  Status s = NotFoundError("cannot open 'a.mp4'");
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.ToString(), "NOT_FOUND: cannot open 'a.mp4'");
  EXPECT_EQ(s.WithContext("video").message(), "video: cannot open 'a.mp4'");
}

TEST(StatusOr, AssignOrReturnPropagatesErrorsAndValues) {
  EXPECT_EQ(*Doubled(4), 8);
  StatusOr<int> bad = Doubled(-1);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(bad.status().message().find("-1"), std::string::npos);
}

}  // namespace
}  // namespace vnect
