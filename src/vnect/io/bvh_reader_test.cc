#include "vnect/io/bvh_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace vnect {
namespace {

// A two-joint chain: root with 6 channels in ZXY order, a child with 3 channels in XYZ order.
constexpr char kTinyBvh[] = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Knee
  {
    OFFSET 0 -10 0
    CHANNELS 3 Xrotation Yrotation Zrotation
    End Site
    {
      OFFSET 0 -5 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.04
1 2 3 0 0 0 0 0 0
1 2 3 90 0 0 0 0 90
)";

TEST(BvhReader, ParsesHierarchyAndMotion) {
  const auto clip = ParseBvh(kTinyBvh, "tiny.bvh");
  ASSERT_TRUE(clip.ok()) << clip.status().ToString();
  ASSERT_EQ(clip->joints.size(), 2u);
  EXPECT_EQ(clip->joints[1].name, "Knee");
  EXPECT_EQ(clip->joints[1].parent, 0);
  EXPECT_EQ(clip->joints[1].first_channel, 6);
  EXPECT_EQ(clip->joints[1].channels[0], BvhChannel::kXrotation);
  ASSERT_TRUE(clip->joints[1].end_site.has_value());
  EXPECT_EQ(clip->num_channels, 9);
  EXPECT_EQ(clip->num_frames(), 2);
  EXPECT_DOUBLE_EQ(clip->frame_time_s, 0.04);
  EXPECT_EQ(clip->frame(1)[3], 90.0);
}

TEST(BvhReader, ForwardKinematicsComposesChannelsInListedOrder) {
  const auto clip = ParseBvh(kTinyBvh, "tiny.bvh");
  ASSERT_TRUE(clip.ok());
  const auto rest = BvhForwardKinematics(*clip, 0);
  EXPECT_TRUE(rest[0].translation().isApprox(Eigen::Vector3d(1, 2, 3)));
  EXPECT_TRUE(rest[1].translation().isApprox(Eigen::Vector3d(1, -8, 3)));
  // Frame 1: the root turns 90° about Z, so the knee (10 below) swings to +X; the knee's own
  // 90° about Z turns its End Site (5 below in its frame) a further 90°, to +Y of the knee.
  const auto posed = BvhForwardKinematics(*clip, 1);
  EXPECT_TRUE(posed[1].translation().isApprox(Eigen::Vector3d(11, 2, 3)));
  const Eigen::Vector3d end = posed[1] * *clip->joints[1].end_site;
  EXPECT_NEAR((end - Eigen::Vector3d(11, 7, 3)).norm(), 0.0, 1e-9);
}

std::string TinyWith(const std::string& from, const std::string& to) {
  std::string text = kTinyBvh;
  const size_t at = text.find(from);
  CHECK_NE(at, std::string::npos) << from;
  return text.substr(0, at) + to + text.substr(at + from.size());
}

TEST(BvhReader, MalformedFilesNameTheLine) {
  const std::pair<std::string, std::string> cases[] = {
      {TinyWith("OFFSET 0 -10 0", "OFFSET 0 x 0"), "tiny.bvh:8: expected a finite number, got 'x'"},
      {TinyWith("Xrotation Yrotation Zrotation", "Qrotation Yrotation Zrotation"),
       "tiny.bvh:9: expected a channel name"},
      {TinyWith("1 2 3 90 0 0 0 0 90\n", "1 2 3 90 0\n"),
       "truncated: 'Frames: 2' but the data ends in frame 2"},
      {std::string(kTinyBvh) + "7\n", "expected end of file after 2 frames"},
      {TinyWith("MOTION", "MOTON"), "tiny.bvh:16: expected 'MOTION' after the hierarchy"},
      {"HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n", "got end of file"},
      {"", "tiny.bvh:1: expected 'HIERARCHY'"},
  };
  for (const auto& [text, expected] : cases) {
    const auto clip = ParseBvh(text, "tiny.bvh");
    ASSERT_FALSE(clip.ok()) << expected;
    EXPECT_NE(clip.status().message().find(expected), std::string::npos) << clip.status().message();
  }
  EXPECT_EQ(ReadBvh("/nonexistent.bvh").status().code(), StatusCode::kNotFound);
}

// A header's frame count is not an allocation size: 'Frames: 1000000000' in a short file asked
// for 72 GB before reading a value (found by review while fuzzing: the ASan build ran out of
// memory); now it is a truncation error.
TEST(BvhReader, AHugeFrameCountInAShortFileIsTruncated) {
  const auto clip = ParseBvh(TinyWith("Frames: 2", "Frames: 1000000000"), "tiny.bvh");
  ASSERT_FALSE(clip.ok());
  EXPECT_NE(clip.status().message().find("truncated: 'Frames: 1000000000' but the data ends in "
                                         "frame 3 after 0 of 9 values"),
            std::string::npos)
      << clip.status().message();
}

// Joints nested deeper than any rig are an error, not a stack overflow of the recursive parser
// (100 000 levels crashed it before; found by review while fuzzing).
TEST(BvhReader, DeeplyNestedJointsAreAnError) {
  std::string text = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\n";
  for (int i = 0; i < 100'000; ++i) text += "JOINT j\n{\nOFFSET 0 1 0\n";
  const auto clip = ParseBvh(text, "deep.bvh");
  ASSERT_FALSE(clip.ok());
  EXPECT_NE(clip.status().message().find("expected joints nested at most 256 deep"),
            std::string::npos)
      << clip.status().message();
}

struct SharedClip {
  const char* path;  // Under ${VNECT_DATA_DIR}/bvh.
  int joints;        // ROOT + JOINTs.
  int frames;
};

// Every file in the shared data, with counts taken from the files' headers.
constexpr SharedClip kSharedClips[] = {
    {"bandai_namco/dataset-1_kick_normal_001.bvh", 22, 358},
    {"bandai_namco/dataset-1_punch_normal_001.bvh", 22, 224},
    {"bandai_namco/dataset-1_run_normal_001.bvh", 22, 24},
    {"bandai_namco/dataset-1_walk_normal_001.bvh", 22, 195},
    {"bandai_namco/dataset-2_wave-right-hand_normal_001.bvh", 22, 187},
    {"cmu/01_01.bvh", 31, 2752},
    {"cmu/131_01.bvh", 31, 994},
    {"cmu/131_03.bvh", 31, 1102},
    {"cmu/cc_002_01.bvh", 101, 171},
    {"cmu/cc_002_03.bvh", 101, 86},
    {"cmu/cc_002_04.bvh", 100, 241},
    {"cmu/cc_005_02.bvh", 100, 562},
    {"cmu/cc_006_10.bvh", 100, 557},
    {"more/bandai_namco/dataset-1_bow_normal_001.bvh", 22, 138},
    {"more/bandai_namco/dataset-1_byebye_normal_001.bvh", 22, 121},
    {"more/bandai_namco/dataset-1_dance-short_normal_001.bvh", 22, 1901},
    {"more/bandai_namco/dataset-1_dash_active_001.bvh", 22, 85},
    {"more/bandai_namco/dataset-1_slash_normal_001.bvh", 22, 402},
    {"more/bandai_namco/dataset-1_walk-back_normal_001.bvh", 22, 31},
    {"more/bandai_namco/dataset-1_walk_old_001.bvh", 22, 285},
    {"more/bandai_namco/dataset-2_raise-up-both-hands_normal_001.bvh", 22, 51},
    {"more/bandai_namco/dataset-2_run_normal_001.bvh", 22, 68},
    {"more/bandai_namco/dataset-2_walk-turn-left_normal_001.bvh", 22, 102},
    {"more/bandai_namco/dataset-2_walk-turn-right_normal_001.bvh", 22, 100},
    {"more/cmu_iclone_ccrig/001_08.bvh", 100, 1305},
    {"more/cmu_iclone_ccrig/002_05.bvh", 100, 927},
    {"more/cmu_iclone_ccrig/002_06.bvh", 100, 1118},
    {"more/cmu_iclone_ccrig/003_01.bvh", 100, 215},
    {"more/cmu_iclone_ccrig/005_06.bvh", 100, 443},
    {"more/cmu_iclone_ccrig/006_14.bvh", 100, 239},
    {"more/cmu_iclone_ccrig/007_12.bvh", 100, 132},
    {"more/cmu_secondlife/05_01_walk.bvh", 165, 599},
    {"more/cmu_secondlife/60_10_salsa_scaled.bvh", 43, 1197},
    {"more/cmu_secondlife/acrnn_martial_04.bvh", 43, 1317},
    {"more/mass_origin_unstated/backflip.bvh", 37, 199},
    {"more/mass_origin_unstated/cart.bvh", 37, 286},
    {"more/mass_origin_unstated/kick.bvh", 37, 231},
};

class SharedBvhFile : public testing::TestWithParam<SharedClip> {};

// Every shared file reads, with the header's joint and frame counts, and forward kinematics keeps
// every bone's length constant over the clip (the Bandai files animate non-root translations, so
// this checks that those channels are read as the rigid offsets they are).
TEST_P(SharedBvhFile, ReadsWithRigidBones) {
  const SharedClip& expected = GetParam();
  const auto clip = ReadBvh(std::string(VNECT_DATA_DIR) + "/bvh/" + expected.path);
  ASSERT_TRUE(clip.ok()) << clip.status().ToString();
  EXPECT_EQ(static_cast<int>(clip->joints.size()), expected.joints);
  EXPECT_EQ(clip->num_frames(), expected.frames);
  const auto first = BvhForwardKinematics(*clip, 0);
  for (int f = 1; f < clip->num_frames(); f += 7) {
    const auto world = BvhForwardKinematics(*clip, f);
    for (size_t j = 1; j < clip->joints.size(); ++j) {
      // Bandai's Hips translate against joint_Root (root motion): not a bone.
      if (clip->joints[j].parent == 0 && clip->joints[j].channels.size() == 6) continue;
      const int p = clip->joints[j].parent;
      const double rest = (first[j].translation() - first[p].translation()).norm();
      const double now = (world[j].translation() - world[p].translation()).norm();
      ASSERT_NEAR(now, rest, 1e-3 * std::max(1.0, rest))
          << clip->joints[j].name << " at frame " << f;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllSharedFiles, SharedBvhFile, testing::ValuesIn(kSharedClips),
                         [](const testing::TestParamInfo<SharedClip>& info) {
                           std::string name = info.param.path;
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace vnect
