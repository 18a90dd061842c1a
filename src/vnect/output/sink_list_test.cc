#include "vnect/output/sink_list.h"

#include <gtest/gtest.h>

namespace vnect {
namespace {

// Counts what it is given; fails its Write() at `fail_at` (a frame index).
class CountingSink : public FrameSink {
 public:
  explicit CountingSink(int64_t fail_at = -1) : fail_at_(fail_at) {}
  Status Write(const FrameResult& result) override {
    if (result.frame.index == fail_at_) return DataLossError("disk full");
    ++written;
    return OkStatus();
  }
  Status Finish() override {
    ++finished;
    return OkStatus();
  }
  bool quit_requested() const override { return quit; }

  int written = 0;
  int finished = 0;
  bool quit = false;

 private:
  int64_t fail_at_;
};

TEST(SinkList, FailingSinkIsLeftOutAndTheOthersAreFinished) {
  SinkList sinks;
  auto first = std::make_unique<CountingSink>();
  auto failing = std::make_unique<CountingSink>(/*fail_at=*/2);
  auto last = std::make_unique<CountingSink>();
  CountingSink* first_ptr = first.get();
  CountingSink* failing_ptr = failing.get();
  CountingSink* last_ptr = last.get();
  sinks.Add(std::move(first));
  sinks.Add(std::move(failing));
  sinks.Add(std::move(last));
  FrameResult result;
  for (int i = 0; i < 2; ++i) {
    result.frame.index = i;
    ASSERT_TRUE(sinks.Write(result).ok());
  }
  result.frame.index = 2;
  EXPECT_EQ(sinks.Write(result).code(), StatusCode::kDataLoss);
  EXPECT_TRUE(sinks.Finish().ok());
  EXPECT_EQ(first_ptr->written, 3);
  EXPECT_EQ(last_ptr->written, 2) << "frame 2 stopped at the failing sink";
  EXPECT_EQ(first_ptr->finished, 1);
  EXPECT_EQ(failing_ptr->finished, 0) << "a failed output is not committed";
  EXPECT_EQ(last_ptr->finished, 1);
}

TEST(SinkList, AnySinkCanAskToQuit) {
  SinkList sinks;
  auto window = std::make_unique<CountingSink>();
  CountingSink* window_ptr = window.get();
  sinks.Add(std::make_unique<CountingSink>());
  sinks.Add(std::move(window));
  EXPECT_FALSE(sinks.quit_requested());
  window_ptr->quit = true;
  EXPECT_TRUE(sinks.quit_requested());
}

}  // namespace
}  // namespace vnect
