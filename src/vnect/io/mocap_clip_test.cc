#include "vnect/io/mocap_clip.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace vnect {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> SharedBvhFiles() {
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(std::string(VNECT_DATA_DIR) + "/bvh")) {
    if (entry.path().extension() == ".bvh") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The rig family each shared folder holds (file name for the mixed folder).
std::string ExpectedRig(const std::string& path) {
  if (path.find("/bandai_namco/") != std::string::npos) return "bandai_namco";
  if (path.find("/cc_") != std::string::npos || path.find("iclone_ccrig") != std::string::npos) {
    return "character_creator";
  }
  if (path.find("/131_") != std::string::npos) return "cmu31_alt";
  if (path.find("/cmu/") != std::string::npos) return "cmu31";
  if (path.find("05_01_walk") != std::string::npos) return "makehuman";
  if (path.find("cmu_secondlife") != std::string::npos) return "secondlife";
  return "motionbuilder";
}

bool Acrobatic(const std::string& path) {
  return path.find("mass_origin_unstated") != std::string::npos;
}

double Dist(const Joints3D& p, Joint a, Joint b) { return (p[a] - p[b]).norm(); }

TEST(MocapClip, FindsEverySharedFile) { EXPECT_EQ(SharedBvhFiles().size(), 37u); }

// Every shared clip maps to 21 joints of a plausible adult in mm, Y-up, standing on the floor.
TEST(MocapClip, EverySharedClipGivesAnUprightHumanInMillimetres) {
  for (const std::string& path : SharedBvhFiles()) {
    SCOPED_TRACE(path);
    const auto clip = LoadMocapClip(path);
    ASSERT_TRUE(clip.ok()) << clip.status().ToString();
    EXPECT_EQ(clip->rig, ExpectedRig(path));
    EXPECT_EQ(clip->up_axis, "+y");
    ASSERT_FALSE(clip->frames_mm.empty());

    int upright = 0;
    std::vector<double> knee_neck, lowest_foot;
    std::map<int, std::pair<double, double>> limb_range;  // Joint → (min, max) length to parent.
    for (const Joints3D& p : clip->frames_mm) {
      const double top = p[kHeadTop].y(), pelvis = p[kPelvis].y();
      if (top > pelvis && pelvis > std::max(p[kLeftAnkle].y(), p[kRightAnkle].y())) ++upright;
      knee_neck.push_back(0.5 * (Dist(p, kLeftKnee, kNeck) + Dist(p, kRightKnee, kNeck)));
      lowest_foot.push_back(
          std::min({p[kLeftAnkle].y(), p[kRightAnkle].y(), p[kLeftToe].y(), p[kRightToe].y()}));
      // Thighs, shins, upper arms and forearms are one bone in every rig: rigid.
      for (const Joint j : {kRightKnee, kRightAnkle, kLeftKnee, kLeftAnkle, kRightElbow,
                            kRightWrist, kLeftElbow, kLeftWrist}) {
        const double length = Dist(p, j, static_cast<Joint>(kJointParent[j]));
        auto [it, inserted] = limb_range.try_emplace(j, length, length);
        it->second = {std::min(it->second.first, length), std::max(it->second.second, length)};
      }
    }
    const double n = static_cast<double>(clip->frames_mm.size());
    EXPECT_GE(upright / n, Acrobatic(path) ? 0.5 : 0.85);
    for (const auto& [joint, range] : limb_range) {
      EXPECT_LT(range.second - range.first, 1.0) << kJointName[joint] << " changes length";
      EXPECT_GT(range.first, 150.0) << kJointName[joint];
      EXPECT_LT(range.second, 600.0) << kJointName[joint];
    }
    // Knee to neck of a standing adult is about 0.55 of the height (VNect normalises it to
    // 920 mm); over a clip its median must lie in a human range.
    std::nth_element(knee_neck.begin(), knee_neck.begin() + knee_neck.size() / 2, knee_neck.end());
    const double median_knee_neck = knee_neck[knee_neck.size() / 2];
    EXPECT_GT(median_knee_neck, 600.0);
    EXPECT_LT(median_knee_neck, 1100.0);
    // The floor: 5 % of frames have a foot lower than this. Clips on raised or uneven ground
    // (CMU 01_08 climbs, 03_01 walks over obstacles) sit higher, but nobody is below the floor.
    std::nth_element(lowest_foot.begin(), lowest_foot.begin() + lowest_foot.size() / 20,
                     lowest_foot.end());
    const double floor_mm = lowest_foot[lowest_foot.size() / 20];
    EXPECT_GT(floor_mm, -50.0);
    EXPECT_LT(floor_mm, 300.0);
  }
}

TEST(MocapClip, DetectsUnitsPerRig) {
  const std::string dir = std::string(VNECT_DATA_DIR) + "/bvh/";
  const std::pair<const char*, const char*> cases[] = {
      {"cmu/01_01.bvh", "cmu (inch/0.45)"},
      {"cmu/cc_002_01.bvh", "cm"},
      {"bandai_namco/dataset-1_walk_normal_001.bvh", "cm"},
      {"more/mass_origin_unstated/kick.bvh", "cm"},
      // Written at 1/128 scale: no common unit fits, so it is scaled to a 1.70 m person.
      {"more/cmu_secondlife/60_10_salsa_scaled.bvh", "unknown (scaled to a 1.70 m person)"},
  };
  for (const auto& [file, unit] : cases) {
    const auto clip = LoadMocapClip(dir + file);
    ASSERT_TRUE(clip.ok()) << clip.status().ToString();
    EXPECT_EQ(clip->unit_name, unit) << file;
  }
}

TEST(MocapClip, CharacterCreatorRootIsReadRelativeToItsOffset) {
  const auto clip = LoadMocapClip(std::string(VNECT_DATA_DIR) + "/bvh/cmu/cc_002_04.bvh");
  ASSERT_TRUE(clip.ok());
  EXPECT_TRUE(clip->root_offset_added);
  // Standing at the start: the pelvis about 1 m above the floor, not at it.
  EXPECT_GT(clip->frames_mm[0][kPelvis].y(), 800.0);
}

TEST(MocapClip, DropsLeadingFramesThatEndInAJump) {
  const std::string dir = std::string(VNECT_DATA_DIR) + "/bvh/";
  const std::pair<const char*, int> cases[] = {
      {"cmu/01_01.bvh", 1},                             // Hand jumps 0.7 m at frame 1 (120 Hz).
      {"more/cmu_iclone_ccrig/007_12.bvh", 1},          // Foot jumps 2.9 m at frame 1.
      {"more/cmu_secondlife/acrnn_martial_04.bvh", 4},  // Blends out of a T-pose.
      {"bandai_namco/dataset-1_walk_normal_001.bvh", 0},
  };
  for (const auto& [file, trimmed] : cases) {
    const auto bvh = ReadBvh(dir + file);
    ASSERT_TRUE(bvh.ok());
    const auto clip = MocapClipFromBvh(*bvh);
    ASSERT_TRUE(clip.ok());
    EXPECT_EQ(clip->trimmed_leading_frames, trimmed) << file;
    EXPECT_EQ(static_cast<int>(clip->frames_mm.size()), bvh->num_frames() - trimmed) << file;
    const auto untrimmed = MocapClipFromBvh(*bvh, {.trim_leading_jumps = false});
    ASSERT_TRUE(untrimmed.ok());
    EXPECT_EQ(untrimmed->frames_mm.size(), static_cast<size_t>(bvh->num_frames()));
  }
}

TEST(MocapClip, OptionsOverrideUnitAndFrameTime) {
  const auto clip = LoadMocapClip(std::string(VNECT_DATA_DIR) + "/bvh/cmu/01_01.bvh",
                                  {.unit_mm = 10.0, .frame_time_s = 0.01});
  ASSERT_TRUE(clip.ok());
  EXPECT_EQ(clip->unit_name, "given");
  EXPECT_DOUBLE_EQ(clip->frame_time_s, 0.01);
  EXPECT_FALSE(MocapClipOptions{.unit_mm = -1}.Validate().ok());
}

TEST(MocapClip, UnknownRigIsAnError) {
  const auto bvh = ParseBvh(
      "HIERARCHY\nROOT Thing\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n"
      "End Site\n{\nOFFSET 0 1 0\n}\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0\n",
      "thing.bvh");
  ASSERT_TRUE(bvh.ok()) << bvh.status().ToString();
  const auto clip = MocapClipFromBvh(*bvh);
  ASSERT_FALSE(clip.ok());
  EXPECT_NE(clip.status().message().find("thing.bvh: unknown rig"), std::string::npos);
}

}  // namespace
}  // namespace vnect
