#include "vnect/pipeline/bounded_queue.h"

#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "vnect/pipeline/latency_stats.h"

namespace vnect {
namespace {

TEST(BoundedQueue, DropsTheOldestWhenFull) {
  BoundedQueue<int> queue(2);
  EXPECT_EQ(queue.PushDroppingOldest(1), 0);
  EXPECT_EQ(queue.PushDroppingOldest(2), 0);
  EXPECT_EQ(queue.PushDroppingOldest(3), 1);
  EXPECT_EQ(queue.size(), 2u);
  EXPECT_EQ(queue.Pop(), 2);
  EXPECT_EQ(queue.Pop(), 3);
}

TEST(BoundedQueue, BlockingPushLosesNothingAcrossThreads) {
  BoundedQueue<int> queue(3);
  std::thread producer([&] {
    for (int i = 0; i < 1000; ++i) ASSERT_TRUE(queue.Push(i));
    queue.Close();
  });
  std::vector<int> got;
  while (auto item = queue.Pop()) {
    EXPECT_LE(queue.size(), 3u);
    got.push_back(*item);
  }
  producer.join();
  ASSERT_EQ(got.size(), 1000u);
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(got[i], i);
}

TEST(BoundedQueue, CloseDrainsThenEnds) {
  BoundedQueue<int> queue(4);
  ASSERT_TRUE(queue.Push(7));
  queue.Close();
  EXPECT_FALSE(queue.Push(8));
  EXPECT_EQ(queue.PushDroppingOldest(9), -1);
  EXPECT_EQ(queue.Pop(), 7);
  EXPECT_EQ(queue.Pop(), std::nullopt);
}

TEST(LatencyStats, NearestRankQuantiles) {
  LatencyStats stats;
  EXPECT_EQ(stats.QuantileMicros(0.5), 0);
  for (int i = 100; i >= 1; --i) stats.Add(i);
  EXPECT_EQ(stats.QuantileMicros(0.5), 50);
  EXPECT_EQ(stats.QuantileMicros(0.99), 99);
  EXPECT_EQ(stats.QuantileMicros(1.0), 100);
  EXPECT_EQ(stats.QuantileMicros(0.0), 1);
  EXPECT_DOUBLE_EQ(stats.MeanMicros(), 50.5);
}

}  // namespace
}  // namespace vnect
