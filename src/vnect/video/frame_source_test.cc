#include "vnect/video/frame_source.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "vnect/core/testing/temp_dir.h"

namespace vnect {
namespace {

namespace fs = std::filesystem;

const std::string kVideo = std::string(VNECT_DATA_DIR) + "/video/single_person_white_bg.mp4";
const std::string kImages = std::string(VNECT_DATA_DIR) + "/images";

// A fresh, empty folder for one test.
fs::path TempDir(const std::string& name) { return testing::FreshTempDir("video_test", name); }

std::vector<Frame> ReadAll(FrameSource& source) {
  std::vector<Frame> frames;
  while (true) {
    auto next = source.Next();
    EXPECT_TRUE(next.ok()) << next.status().ToString();
    if (!next.ok() || !next->has_value()) break;
    frames.push_back(std::move(**next));
  }
  return frames;
}

TEST(FrameSource, ClassifiesInputs) {
  EXPECT_EQ(ClassifyInput("0"), InputKind::kCamera);
  EXPECT_EQ(ClassifyInput("12"), InputKind::kCamera);
  EXPECT_EQ(ClassifyInput("rtsp://127.0.0.1:8554/live"), InputKind::kStream);
  EXPECT_EQ(ClassifyInput("http://example.org/a.mjpg"), InputKind::kStream);
  EXPECT_EQ(ClassifyInput(kImages), InputKind::kImageFolder);
  EXPECT_EQ(ClassifyInput(kImages + "/*.jpg"), InputKind::kImageGlob);
  EXPECT_EQ(ClassifyInput(kImages + "/standing_white_bg.jpg"), InputKind::kImageFile);
  EXPECT_EQ(ClassifyInput(kVideo), InputKind::kVideoFile);
  EXPECT_EQ(ClassifyInput("/no/such/file.mp4"), InputKind::kVideoFile);
}

TEST(FrameSource, ReadsEveryFrameOfTheVideoWithItsTimestamps) {
  auto source = OpenFrameSource(kVideo, {});
  ASSERT_TRUE(source.ok()) << source.status().ToString();
  EXPECT_FALSE((*source)->live());
  EXPECT_EQ((*source)->frame_size(), cv::Size(960, 540));
  EXPECT_DOUBLE_EQ((*source)->fps(), 25.0);
  std::vector<Frame> frames = ReadAll(**source);
  // 8.3 s at 25 frames/s (data/README.md).
  ASSERT_GE(frames.size(), 205u);
  ASSERT_LE(frames.size(), 210u);
  EXPECT_EQ(static_cast<int64_t>(frames.size()), (*source)->expected_frames());
  for (size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i].index, static_cast<int64_t>(i));
    EXPECT_EQ(frames[i].bgr.type(), CV_8UC3);
    EXPECT_EQ(frames[i].bgr.size(), cv::Size(960, 540));
    // The container's timestamps: 40 ms apart at 25 frames/s.
    EXPECT_NEAR(frames[i].timestamp_us, static_cast<int64_t>(i) * 40000, 1000) << i;
    if (i > 0) EXPECT_GT(frames[i].timestamp_us, frames[i - 1].timestamp_us);
  }
}

TEST(FrameSource, StartAndMaxFramesSelectARange) {
  FrameSourceOptions options;
  options.start_frame = 10;
  options.max_frames = 5;
  auto source = OpenFrameSource(kVideo, options);
  ASSERT_TRUE(source.ok()) << source.status().ToString();
  EXPECT_EQ((*source)->expected_frames(), 5);
  std::vector<Frame> frames = ReadAll(**source);
  ASSERT_EQ(frames.size(), 5u);
  EXPECT_EQ(frames[0].index, 10);
  EXPECT_NEAR(frames[0].timestamp_us, 400000, 1000);
  EXPECT_EQ(frames[4].index, 14);

  // The frame at --start equals the frame reached by reading from the beginning.
  auto from_zero = OpenFrameSource(kVideo, {});
  ASSERT_TRUE(from_zero.ok());
  cv::Mat tenth;
  for (int i = 0; i <= 10; ++i) tenth = (**(*from_zero)->Next()).bgr;
  EXPECT_EQ(cv::norm(tenth, frames[0].bgr, cv::NORM_INF), 0.0);
}

TEST(FrameSource, RealtimePlaysAFileAtItsFrameRateAsALiveSource) {
  FrameSourceOptions options;
  options.max_frames = 6;
  auto paced = OpenFrameSource(kVideo, options);
  ASSERT_TRUE(paced.ok());
  EXPECT_FALSE((*paced)->live());

  options.realtime = true;
  auto source = OpenFrameSource(kVideo, options);
  ASSERT_TRUE(source.ok()) << source.status().ToString();
  EXPECT_TRUE((*source)->live());  // A consumer that falls behind now drops frames.
  const auto start = std::chrono::steady_clock::now();
  std::vector<Frame> frames = ReadAll(**source);
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(frames.size(), 6u);
  // The file's own timestamps are kept (not arrival times)...
  EXPECT_NEAR(frames[5].timestamp_us, 200000, 1000);
  // ...and the sixth frame is not handed out before its time, 5 frame intervals (0.2 s) after
  // the first. (A lower bound only: a loaded machine can only make it later.)
  EXPECT_GE(elapsed_s, 0.195);
}

TEST(FrameSource, StartPastTheEndIsAnError) {
  FrameSourceOptions options;
  options.start_frame = 100000;
  auto source = OpenFrameSource(kVideo, options);
  ASSERT_FALSE(source.ok());
  EXPECT_EQ(source.status().code(), StatusCode::kOutOfRange);
  EXPECT_NE(source.status().message().find("--start"), std::string::npos);
}

// The shared video (208 frames, its index at the start) cut after `keep_bytes` bytes.
std::string TruncatedCopy(const fs::path& dir, size_t keep_bytes) {
  std::ifstream in(kVideo, std::ios::binary);
  std::string bytes(keep_bytes, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(keep_bytes));
  const std::string path = (dir / "truncated.mp4").string();
  std::ofstream(path, std::ios::binary).write(bytes.data(), in.gcount());
  return path;
}

TEST(FrameSource, TruncatedVideoIsDataLossNamingTheFrameAfterTheLastGoodOne) {
  const std::string path = TruncatedCopy(TempDir("truncated"), 700'000);  // About half.
  auto source = OpenFrameSource(path, {});
  ASSERT_TRUE(source.ok()) << source.status().ToString();
  EXPECT_EQ((*source)->expected_frames(), 208) << "the container still states every frame";
  int64_t frames = 0;
  Status end;
  while (true) {
    auto next = (*source)->Next();
    if (!next.ok()) {
      end = next.status();
      break;
    }
    if (!next->has_value()) break;
    EXPECT_EQ((**next).index, frames);
    ++frames;
  }
  EXPECT_GT(frames, 50);
  EXPECT_LT(frames, 208);
  ASSERT_EQ(end.code(), StatusCode::kDataLoss) << end.ToString();
  EXPECT_NE(end.message().find("from frame " + std::to_string(frames) + " on"), std::string::npos)
      << end.message();
  EXPECT_NE(end.message().find("208"), std::string::npos) << end.message();
}

TEST(FrameSource, MaxFramesBeforeATruncationEndsNormally) {
  FrameSourceOptions options;
  options.max_frames = 20;
  auto source = OpenFrameSource(TruncatedCopy(TempDir("truncated_max"), 700'000), options);
  ASSERT_TRUE(source.ok()) << source.status().ToString();
  EXPECT_EQ(ReadAll(**source).size(), 20u);
}

TEST(FrameSource, CompleteVideosOfEveryContainerEndWithoutAnError) {
  // MKV states no frame count (OpenCV estimates it from the duration); AVI and MP4 do.
  const fs::path dir = TempDir("containers");
  for (const auto& [name, fourcc] : {std::pair{"clip.mkv", cv::VideoWriter::fourcc('m', 'p', '4', 'v')},
                                     std::pair{"clip.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G')},
                                     std::pair{"clip.mp4", cv::VideoWriter::fourcc('m', 'p', '4', 'v')}}) {
    const std::string path = (dir / name).string();
    {
      cv::VideoWriter writer(path, cv::CAP_FFMPEG, fourcc, 25, cv::Size(64, 48));
      ASSERT_TRUE(writer.isOpened()) << path;
      for (int i = 0; i < 50; ++i) writer.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar(i, 2 * i, 3 * i)));
    }
    auto source = OpenFrameSource(path, {});
    ASSERT_TRUE(source.ok()) << source.status().ToString();
    EXPECT_EQ(ReadAll(**source).size(), 50u) << path;  // ReadAll fails on an error.
  }
}

TEST(FrameSource, ImageGlobGivesSortedFramesAtTheFallbackRate) {
  FrameSourceOptions options;
  options.fallback_fps = 10.0;
  auto source = OpenFrameSource(kImages + "/*.jpg", options);
  ASSERT_TRUE(source.ok()) << source.status().ToString();
  std::vector<Frame> frames = ReadAll(**source);
  ASSERT_GE(frames.size(), 3u);  // standing_white_bg, sitting_street, coco_241, coco_415.
  EXPECT_EQ(static_cast<int64_t>(frames.size()), (*source)->expected_frames());
  for (size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i].timestamp_us, static_cast<int64_t>(i) * 100000);
    EXPECT_FALSE(frames[i].bgr.empty());
  }
}

TEST(FrameSource, ImageFolderListsOnlyImages) {
  fs::path dir = TempDir("folder");
  cv::imwrite((dir / "b.png").string(), cv::Mat(20, 30, CV_8UC3, cv::Scalar(1, 2, 3)));
  cv::imwrite((dir / "a.png").string(), cv::Mat(20, 30, CV_8UC1, cv::Scalar(9)));
  std::ofstream(dir / "notes.txt") << "not an image";
  auto source = OpenFrameSource(dir.string(), {});
  ASSERT_TRUE(source.ok()) << source.status().ToString();
  std::vector<Frame> frames = ReadAll(**source);
  ASSERT_EQ(frames.size(), 2u);
  // Name order; the grey image comes out as BGR.
  EXPECT_EQ(frames[0].bgr.type(), CV_8UC3);
  EXPECT_EQ(frames[0].bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(9, 9, 9));
  EXPECT_EQ(frames[1].bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(1, 2, 3));
}

TEST(FrameSource, ImagesOfOtherSizesAreLetterboxedOntoTheFirst) {
  fs::path dir = TempDir("sizes");
  cv::imwrite((dir / "a.png").string(), cv::Mat(40, 60, CV_8UC3, cv::Scalar(10, 10, 10)));
  // Twice as wide, same height: scaled by 1/2 to 60×20, with black bands above and below.
  cv::imwrite((dir / "b.png").string(), cv::Mat(40, 120, CV_8UC3, cv::Scalar(200, 200, 200)));
  auto source = OpenFrameSource(dir.string(), {});
  ASSERT_TRUE(source.ok()) << source.status().ToString();
  std::vector<Frame> frames = ReadAll(**source);
  ASSERT_EQ(frames.size(), 2u);
  ASSERT_EQ(frames[1].bgr.size(), cv::Size(60, 40));
  EXPECT_EQ(frames[1].bgr.at<cv::Vec3b>(2, 30), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(frames[1].bgr.at<cv::Vec3b>(20, 30), cv::Vec3b(200, 200, 200));
  EXPECT_EQ(frames[1].bgr.at<cv::Vec3b>(37, 30), cv::Vec3b(0, 0, 0));
}

TEST(FrameSource, MissingFileIsNotFound) {
  auto source = OpenFrameSource("/no/such/video.mp4", {});
  ASSERT_FALSE(source.ok());
  EXPECT_EQ(source.status().code(), StatusCode::kNotFound);
  EXPECT_NE(source.status().message().find("/no/such/video.mp4"), std::string::npos);
}

TEST(FrameSource, FileThatIsNotAVideoIsInvalid) {
  fs::path dir = TempDir("notvideo");
  fs::path path = dir / "clip.mp4";
  std::ofstream(path) << "this is text, not a video\n";
  auto source = OpenFrameSource(path.string(), {});
  ASSERT_FALSE(source.ok());
  EXPECT_EQ(source.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(source.status().message().find("not a video"), std::string::npos);
}

TEST(FrameSource, VideoWithoutFramesIsAnError) {
  fs::path dir = TempDir("empty");
  fs::path path = dir / "empty.avi";
  {
    cv::VideoWriter writer(path.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25,
                           cv::Size(64, 48));
    ASSERT_TRUE(writer.isOpened());
  }
  ASSERT_TRUE(fs::exists(path));
  auto source = OpenFrameSource(path.string(), {});
  ASSERT_FALSE(source.ok());
  EXPECT_TRUE(source.status().code() == StatusCode::kOutOfRange ||
              source.status().code() == StatusCode::kInvalidArgument)
      << source.status().ToString();
}

TEST(FrameSource, MissingCameraIsNotFound) {
  auto source = OpenFrameSource("97", {});
  ASSERT_FALSE(source.ok());
  EXPECT_EQ(source.status().code(), StatusCode::kNotFound);
  EXPECT_NE(source.status().message().find("/dev/video97"), std::string::npos);
}

TEST(FrameSource, GlobMatchingNothingIsNotFound) {
  auto source = OpenFrameSource(kImages + "/*.nothing_has_this", {});
  ASSERT_FALSE(source.ok());
  EXPECT_EQ(source.status().code(), StatusCode::kNotFound);
}

TEST(FrameSource, RejectsBadOptions) {
  FrameSourceOptions options;
  options.max_frames = 0;
  EXPECT_FALSE(options.Validate().ok());
  options.max_frames = -1;
  options.start_frame = -3;
  EXPECT_FALSE(options.Validate().ok());
  EXPECT_FALSE(OpenFrameSource(kVideo, options).ok());
}

}  // namespace
}  // namespace vnect
