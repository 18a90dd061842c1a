// Runs the built `vnect synth` and `vnect eval` as a user would: good runs write complete files,
// bad inputs exit non-zero with a message naming the file (and line, field) and leave no output.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "vnect/core/testing/temp_dir.h"

namespace vnect {
namespace {

namespace fs = std::filesystem;

const std::string kVnect = std::string(VNECT_BINARY_DIR) + "/apps/vnect/vnect";
const std::string kClip =
    std::string(VNECT_DATA_DIR) + "/bvh/bandai_namco/dataset-1_run_normal_001.bvh";  // 24 frames.

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together.
};

CommandResult Vnect(const std::string& args) {
  const std::string command = kVnect + " " + args + " 2>&1";
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

fs::path TempDir(const std::string& name) { return testing::FreshTempDir("synth_eval_test", name); }

std::string Slurp(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

int CountLines(const fs::path& path) {
  const std::string text = Slurp(path);
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

bool FolderIsEmpty(const fs::path& dir) { return fs::is_empty(dir); }

TEST(SynthEvalCommand, NoiseFreeTruthEvaluatesToZeroError) {
  const fs::path dir = TempDir("noise_free");
  const std::string obs = (dir / "obs.jsonl").string(), truth = (dir / "truth.jsonl").string();
  const CommandResult synth =
      Vnect("synth --bvh " + kClip + " --out " + obs + " --truth " + truth + " --noise-free");
  ASSERT_EQ(synth.exit_code, 0) << synth.output;
  EXPECT_EQ(CountLines(obs), 24);
  EXPECT_EQ(CountLines(truth), 24);
  EXPECT_FALSE(fs::exists(obs + ".tmp"));
  const CommandResult eval = Vnect("eval --pred " + truth + " --truth " + truth + " --json");
  ASSERT_EQ(eval.exit_code, 0) << eval.output;
  const nlohmann::json m = nlohmann::json::parse(eval.output);
  EXPECT_EQ(m["matched_frames"], 24);
  EXPECT_NEAR(m["mpjpe_mm"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(m["pck"].get<double>(), 1.0, 1e-12);
}

TEST(SynthEvalCommand, SameSeedGivesIdenticalFiles) {
  const fs::path dir = TempDir("seed");
  for (const char* name : {"a", "b"}) {
    const CommandResult r =
        Vnect("synth --bvh " + kClip + " --seed 7 --out " + (dir / name).string() +
              ".obs --truth " + (dir / name).string() + ".truth");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  EXPECT_EQ(Slurp(dir / "a.obs"), Slurp(dir / "b.obs"));
}

// A named setting, the clip's facts, the true floor in every truth line, and one eval of several
// predictions (a JSON line each, with every grounding key; null where pred has no contacts).
TEST(SynthEvalCommand, NamedNoiseInfoFloorAndSeveralPreds) {
  const fs::path dir = TempDir("named");
  const std::string obs = (dir / "obs.jsonl").string(), truth = (dir / "truth.jsonl").string();
  const CommandResult synth = Vnect("synth --bvh " + kClip + " --noise outliers --out " + obs +
                                    " --truth " + truth + " --info " + (dir / "info.json").string());
  ASSERT_EQ(synth.exit_code, 0) << synth.output;
  const nlohmann::json info = nlohmann::json::parse(Slurp(dir / "info.json"));
  EXPECT_EQ(info["frames"], 24);
  EXPECT_GT(info["stature_mm"].get<double>(), 1400.0);
  EXPECT_LT(info["stature_mm"].get<double>(), 2000.0);
  const nlohmann::json first_truth = nlohmann::json::parse(Slurp(truth).substr(0, Slurp(truth).find('\n')));
  EXPECT_EQ(first_truth["ground"]["state"], "given");
  EXPECT_EQ(first_truth["ground"]["normal"], info["floor"]["normal"]);

  // Default noise by name is the default noise.
  const std::string named_default = (dir / "named_default.jsonl").string();
  const std::string plain_default = (dir / "plain_default.jsonl").string();
  ASSERT_EQ(Vnect("synth --bvh " + kClip + " --noise default --out " + named_default +
                  " --truth " + (dir / "t1").string()).exit_code, 0);
  ASSERT_EQ(Vnect("synth --bvh " + kClip + " --out " + plain_default + " --truth " +
                  (dir / "t2").string()).exit_code, 0);
  EXPECT_EQ(Slurp(named_default), Slurp(plain_default));
  EXPECT_NE(Slurp(named_default), Slurp(obs));

  const CommandResult eval =
      Vnect("eval --truth " + truth + " --json --pred " + truth + " " + (dir / "t2").string());
  ASSERT_EQ(eval.exit_code, 0) << eval.output;
  const size_t newline = eval.output.find('\n');
  const nlohmann::json same = nlohmann::json::parse(eval.output.substr(0, newline));
  const nlohmann::json other = nlohmann::json::parse(eval.output.substr(newline + 1));
  EXPECT_NEAR(same["mpjpe_mm"].get<double>(), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(same["foot_skating_mm_per_frame"].get<double>(),
                   same["truth_foot_skating_mm_per_frame"].get<double>());
  EXPECT_TRUE(same["contact_flags"].is_null());
  EXPECT_TRUE(same["world_on_floor_fraction"].is_null());
  EXPECT_NEAR(same["size_ratio"].get<double>(), 1.0, 1e-9);
  EXPECT_EQ(other["matched_frames"], 24);  // The same clip's truth: the same poses.
  EXPECT_NEAR(other["mpjpe_mm"].get<double>(), 0.0, 1e-9);
}

TEST(SynthEvalCommand, MissingPredFramesAreReportedNotFatal) {
  const fs::path dir = TempDir("missing");
  const std::string truth = (dir / "truth.jsonl").string();
  ASSERT_EQ(Vnect("synth --bvh " + kClip + " --out " + (dir / "obs").string() + " --truth " + truth)
                .exit_code,
            0);
  std::ifstream in(truth);
  std::ofstream pred(dir / "pred.jsonl");
  std::string line;
  for (int i = 0; std::getline(in, line); ++i) {
    if (i != 3 && i != 10) pred << line << '\n';
  }
  pred.close();
  const CommandResult eval =
      Vnect("eval --pred " + (dir / "pred.jsonl").string() + " --truth " + truth + " --json");
  ASSERT_EQ(eval.exit_code, 0) << eval.output;
  const nlohmann::json m = nlohmann::json::parse(eval.output);
  EXPECT_EQ(m["missing_frames"], 2);
  EXPECT_EQ(m["missing_frame_numbers"], nlohmann::json({3, 10}));
}

TEST(SynthEvalCommand, BadInputsFailWithoutOutput) {
  const fs::path dir = TempDir("bad");
  const fs::path out_dir = dir / "out";
  fs::create_directories(out_dir);
  const std::string outputs = " --out " + (out_dir / "obs.jsonl").string() + " --truth " +
                              (out_dir / "truth.jsonl").string();
  std::ofstream(dir / "broken.bvh") << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 zero 0\n";
  const std::pair<std::string, std::string> cases[] = {
      {"synth --bvh /no/such.bvh" + outputs, "cannot open BVH file '/no/such.bvh'"},
      {"synth --bvh " + (dir / "broken.bvh").string() + outputs,
       "broken.bvh:4: expected a finite number, got 'zero'"},
      {"synth --bvh " + kClip + " --image-size 640" + outputs, "--image-size"},
      {"synth --bvh " + kClip + " --missing-rate 2" + outputs, "rates must be in [0, 1]"},
      {"synth --bvh " + kClip + " --noise loud" + outputs, "no noise setting 'loud' (there are: default"},
      {"synth --bvh " + kClip + " --scale 3" + outputs, "P^L scale must be in [0.5, 2]"},
  };
  for (const auto& [args, words] : cases) {
    const CommandResult r = Vnect(args);
    EXPECT_NE(r.exit_code, 0) << args;
    EXPECT_NE(r.output.find(words), std::string::npos) << r.output;
    EXPECT_TRUE(FolderIsEmpty(out_dir)) << args;
  }

  const nlohmann::json good = {
      {"frame", 0},
      {"timestamp_us", 0},
      {"joints_3d_global", std::vector<std::array<double, 3>>(21, {1.0, 2.0, 3000.0})}};
  std::ofstream(dir / "good.jsonl") << good.dump() << "\n";
  nlohmann::json second = good;
  second["frame"] = 1;
  second["timestamp_us"] = 1;
  std::string nan_line = second.dump();
  nan_line.replace(nan_line.find("1.0"), 3, "NaN");  // joints_3d_global[0][0], as Python writes it.
  std::ofstream(dir / "nan.jsonl") << good.dump() << "\n" << nan_line << "\n";
  const CommandResult nan = Vnect("eval --pred " + (dir / "nan.jsonl").string() + " --truth " +
                                  (dir / "good.jsonl").string());
  EXPECT_NE(nan.exit_code, 0);
  EXPECT_NE(
      nan.output.find("nan.jsonl:2: field 'joints_3d_global[0][0]': not a finite number (NaN)"),
      std::string::npos)
      << nan.output;
  const CommandResult none =
      Vnect("eval --pred /no/pred.jsonl --truth " + (dir / "good.jsonl").string());
  EXPECT_NE(none.exit_code, 0);
  EXPECT_NE(none.output.find("/no/pred.jsonl"), std::string::npos) << none.output;
}

}  // namespace
}  // namespace vnect
