#include "vnect/io/bvh_reader.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

namespace vnect {
namespace {

// Splits BVH text into whitespace-separated tokens, remembering each token's line for errors.
class Tokenizer {
 public:
  Tokenizer(std::string_view text, std::string name) : text_(text), name_(std::move(name)) {}

  bool AtEnd() {
    SkipSpace();
    return pos_ >= text_.size();
  }

  // The next token, or an empty view at the end of the text.
  std::string_view Next() {
    SkipSpace();
    const size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    token_line_ = line_;
    return text_.substr(start, pos_ - start);
  }

  Status Expect(std::string_view expected) {
    const std::string_view got = Next();
    if (got != expected) return Error(std::string("'").append(expected).append("'"), got);
    return OkStatus();
  }

  StatusOr<double> NextDouble() {
    const std::string_view token = Next();
    double value = 0.0;
    const char* begin = token.data();
    const char* end = token.data() + token.size();
    if (!token.empty() && *begin == '+') ++begin;
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    if (token.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
      return Error("a finite number", token);
    }
    return value;
  }

  StatusOr<int> NextInt() {
    const std::string_view token = Next();
    int value = 0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (token.empty() || ec != std::errc() || ptr != token.data() + token.size()) {
      return Error("an integer", token);
    }
    return value;
  }

  // The rest of the current line (for joint names, which may contain spaces).
  std::string_view RestOfLine() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
    const size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '\r') ++pos_;
    token_line_ = line_;
    std::string_view rest = text_.substr(start, pos_ - start);
    while (!rest.empty() && std::isspace(static_cast<unsigned char>(rest.back())))
      rest.remove_suffix(1);
    return rest;
  }

  Status Error(const std::string& what, std::string_view got) const {
    std::string message =
        name_ + ":" + std::to_string(token_line_) + ": expected " + what + ", got ";
    if (got.empty()) {
      message += "end of file";
    } else {
      message.append("'").append(got).append("'");
    }
    return DataLossError(std::move(message));
  }

 private:
  void SkipSpace() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }

  std::string_view text_;
  std::string name_;
  size_t pos_ = 0;
  int line_ = 1;
  int token_line_ = 1;
};

std::optional<BvhChannel> ChannelFromName(std::string_view name) {
  // Some exporters write lower-case channel names.
  std::string lower(name);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "xposition") return BvhChannel::kXposition;
  if (lower == "yposition") return BvhChannel::kYposition;
  if (lower == "zposition") return BvhChannel::kZposition;
  if (lower == "xrotation") return BvhChannel::kXrotation;
  if (lower == "yrotation") return BvhChannel::kYrotation;
  if (lower == "zrotation") return BvhChannel::kZrotation;
  return std::nullopt;
}

StatusOr<Eigen::Vector3d> ParseOffset(Tokenizer& tokens) {
  VNECT_RETURN_IF_ERROR(tokens.Expect("OFFSET"));
  Eigen::Vector3d offset;
  for (int i = 0; i < 3; ++i) {
    VNECT_ASSIGN_OR_RETURN(offset[i], tokens.NextDouble());
  }
  return offset;
}

// How deep joints may nest; real rigs nest far less deep. The parser recurses once per level, so
// without a limit a file of nested JOINTs could overflow the stack.
constexpr int kMaxJointDepth = 256;

// Parses the body of a ROOT or JOINT after its name, up to and including its closing brace.
// `depth` is 0 for the root.
Status ParseJointBody(Tokenizer& tokens, int parent, int depth, std::string name, BvhClip& clip) {
  if (depth > kMaxJointDepth) {
    return tokens.Error("joints nested at most " + std::to_string(kMaxJointDepth) + " deep",
                        "JOINT '" + name + "' at depth " + std::to_string(depth));
  }
  VNECT_RETURN_IF_ERROR(tokens.Expect("{"));
  const int index = static_cast<int>(clip.joints.size());
  clip.joints.emplace_back();
  clip.joints[index].name = std::move(name);
  clip.joints[index].parent = parent;
  VNECT_ASSIGN_OR_RETURN(clip.joints[index].offset, ParseOffset(tokens));
  while (true) {
    const std::string_view token = tokens.Next();
    if (token == "CHANNELS") {
      if (!clip.joints[index].channels.empty()) {
        return tokens.Error("one CHANNELS line in joint '" + clip.joints[index].name + "'", token);
      }
      VNECT_ASSIGN_OR_RETURN(const int count, tokens.NextInt());
      if (count < 0 || count > 6)
        return tokens.Error("a channel count of 0 to 6", std::to_string(count));
      clip.joints[index].first_channel = clip.num_channels;
      for (int i = 0; i < count; ++i) {
        const std::string_view channel_name = tokens.Next();
        const std::optional<BvhChannel> channel = ChannelFromName(channel_name);
        if (!channel.has_value()) {
          return tokens.Error("a channel name (Xposition ... Zrotation)", channel_name);
        }
        clip.joints[index].channels.push_back(*channel);
      }
      clip.num_channels += count;
    } else if (token == "JOINT") {
      const std::string child_name(tokens.RestOfLine());
      if (child_name.empty()) return tokens.Error("a joint name after JOINT", "");
      VNECT_RETURN_IF_ERROR(ParseJointBody(tokens, index, depth + 1, child_name, clip));
    } else if (token == "End") {
      VNECT_RETURN_IF_ERROR(tokens.Expect("Site"));
      VNECT_RETURN_IF_ERROR(tokens.Expect("{"));
      VNECT_ASSIGN_OR_RETURN(clip.joints[index].end_site, ParseOffset(tokens));
      VNECT_RETURN_IF_ERROR(tokens.Expect("}"));
    } else if (token == "}") {
      return OkStatus();
    } else {
      return tokens.Error(
          "CHANNELS, JOINT, End Site or '}' in joint '" + clip.joints[index].name + "'", token);
    }
  }
}

Eigen::Matrix3d AxisRotation(BvhChannel channel, double degrees) {
  const double rad = degrees * M_PI / 180.0;
  switch (channel) {
    case BvhChannel::kXrotation:
      return Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
    case BvhChannel::kYrotation:
      return Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
    case BvhChannel::kZrotation:
      return Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    default:
      LOG(FATAL) << "not a rotation channel";
  }
}

}  // namespace

std::span<const double> BvhClip::frame(int index) const {
  CHECK_GE(index, 0);
  CHECK_LT(index, num_frames());
  return std::span<const double>(motion).subspan(static_cast<size_t>(index) * num_channels,
                                                 num_channels);
}

int BvhClip::FindJoint(std::string_view name) const {
  for (size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

StatusOr<BvhClip> ParseBvh(std::string_view text, const std::string& name) {
  Tokenizer tokens(text, name);
  BvhClip clip;
  clip.path = name;
  VNECT_RETURN_IF_ERROR(tokens.Expect("HIERARCHY"));
  VNECT_RETURN_IF_ERROR(tokens.Expect("ROOT"));
  const std::string root_name(tokens.RestOfLine());
  if (root_name.empty()) return tokens.Error("a joint name after ROOT", "");
  VNECT_RETURN_IF_ERROR(ParseJointBody(tokens, -1, 0, root_name, clip));
  {
    const std::string_view token = tokens.Next();
    if (token == "ROOT")
      return tokens.Error("one ROOT (several skeletons are not supported)", token);
    if (token != "MOTION") return tokens.Error("'MOTION' after the hierarchy", token);
  }
  VNECT_RETURN_IF_ERROR(tokens.Expect("Frames:"));
  VNECT_ASSIGN_OR_RETURN(const int num_frames, tokens.NextInt());
  if (num_frames < 0) return tokens.Error("a frame count >= 0", std::to_string(num_frames));
  VNECT_RETURN_IF_ERROR(tokens.Expect("Frame"));
  VNECT_RETURN_IF_ERROR(tokens.Expect("Time:"));
  VNECT_ASSIGN_OR_RETURN(clip.frame_time_s, tokens.NextDouble());
  if (clip.frame_time_s <= 0.0) {
    return tokens.Error("a positive Frame Time", std::to_string(clip.frame_time_s));
  }
  // The header's count is not trusted for the allocation: every value takes at least two bytes
  // of the text ("0 "), so a clip cannot hold more than that (a short file saying 'Frames:
  // 1000000000' asked for 72 GB before; found by review while fuzzing).
  const int64_t num_values = int64_t{num_frames} * clip.num_channels;
  clip.motion.reserve(static_cast<size_t>(std::min<int64_t>(num_values, text.size() / 2 + 1)));
  for (int64_t i = 0; i < num_values; ++i) {
    if (tokens.AtEnd()) {
      return DataLossError(name + ": truncated: 'Frames: " + std::to_string(num_frames) +
                           "' but the data ends in frame " +
                           std::to_string(i / clip.num_channels + 1) + " after " +
                           std::to_string(i % clip.num_channels) + " of " +
                           std::to_string(clip.num_channels) + " values");
    }
    VNECT_ASSIGN_OR_RETURN(const double value, tokens.NextDouble());
    clip.motion.push_back(value);
  }
  if (!tokens.AtEnd()) {
    const std::string_view extra = tokens.Next();
    return tokens.Error("end of file after " + std::to_string(num_frames) + " frames of " +
                            std::to_string(clip.num_channels) + " values (is 'Frames:' right?)",
                        extra);
  }
  return clip;
}

StatusOr<BvhClip> ReadBvh(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in.is_open()) return NotFoundError("cannot open BVH file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return DataLossError("error reading '" + path + "'");
  return ParseBvh(text.str(), path);
}

std::vector<Eigen::Isometry3d> BvhForwardKinematics(const BvhClip& clip, int frame) {
  const std::span<const double> values = clip.frame(frame);
  std::vector<Eigen::Isometry3d> world(clip.joints.size());
  for (size_t j = 0; j < clip.joints.size(); ++j) {
    const BvhJoint& joint = clip.joints[j];
    Eigen::Vector3d translation = joint.offset;
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    for (size_t c = 0; c < joint.channels.size(); ++c) {
      const double v = values[joint.first_channel + c];
      switch (joint.channels[c]) {
        case BvhChannel::kXposition:
          translation.x() = v;
          break;
        case BvhChannel::kYposition:
          translation.y() = v;
          break;
        case BvhChannel::kZposition:
          translation.z() = v;
          break;
        default:
          rotation = rotation * AxisRotation(joint.channels[c], v);
      }
    }
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    local.translation() = translation;
    local.linear() = rotation;
    world[j] = joint.parent < 0 ? local : world[joint.parent] * local;
  }
  return world;
}

}  // namespace vnect
