#include "vnect/video/video_writer.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "vnect/core/testing/temp_dir.h"
#include "vnect/video/frame_source.h"

namespace vnect {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) { return testing::FreshTempDir("writer_test", name); }

TEST(VideoFileWriter, WritesAVideoThatReadsBack) {
  fs::path dir = TempDir("roundtrip");
  std::string path = (dir / "out.mp4").string();
  auto writer = VideoFileWriter::Open(path, 25.0, cv::Size(64, 48));
  ASSERT_TRUE(writer.ok()) << writer.status().ToString();
  for (int i = 0; i < 10; ++i) {
    ASSERT_TRUE((*writer)->Write(cv::Mat(48, 64, CV_8UC3, cv::Scalar(i * 20, 100, 200))).ok());
  }
  // A frame of another size is resized, not rejected.
  ASSERT_TRUE((*writer)->Write(cv::Mat(96, 128, CV_8UC3, cv::Scalar(0, 0, 0))).ok());
  EXPECT_FALSE(fs::exists(path)) << "the final file appears only at Finish()";
  ASSERT_TRUE((*writer)->Finish().ok());
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1)
      << "no temporary left behind";

  auto source = OpenFrameSource(path, {});
  ASSERT_TRUE(source.ok()) << source.status().ToString();
  EXPECT_EQ((*source)->frame_size(), cv::Size(64, 48));
  int frames = 0;
  while (true) {
    auto next = (*source)->Next();
    ASSERT_TRUE(next.ok());
    if (!next->has_value()) break;
    ++frames;
  }
  EXPECT_EQ(frames, 11);
}

TEST(VideoFileWriter, AbandonedWriterLeavesNothing) {
  fs::path dir = TempDir("abandoned");
  {
    auto writer = VideoFileWriter::Open((dir / "out.mp4").string(), 25.0, cv::Size(64, 48));
    ASSERT_TRUE(writer.ok());
    ASSERT_TRUE((*writer)->Write(cv::Mat(48, 64, CV_8UC3, cv::Scalar(1, 2, 3))).ok());
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(VideoFileWriter, UnwritableOrUnknownPathsFailAtOpen) {
  auto missing_dir = VideoFileWriter::Open("/no/such/dir/out.mp4", 25.0, cv::Size(64, 48));
  ASSERT_FALSE(missing_dir.ok());
  EXPECT_EQ(missing_dir.status().code(), StatusCode::kNotFound);
  EXPECT_NE(missing_dir.status().message().find("/no/such/dir"), std::string::npos);

  fs::path dir = TempDir("badext");
  EXPECT_FALSE(VideoFileWriter::Open((dir / "out.xyz").string(), 25.0, cv::Size(64, 48)).ok());
  EXPECT_FALSE(VideoFileWriter::Open(dir.string(), 25.0, cv::Size(64, 48)).ok());
}

}  // namespace
}  // namespace vnect
