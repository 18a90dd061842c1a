#include "vnect/regressor/blazepose/mediapipe_reference.h"

#include <array>
#include <cstdio>
#include <fstream>

#include <glog/logging.h>
#include <nlohmann/json.hpp>

namespace vnect::blazepose::testing {
namespace {

std::vector<Landmark> ReadLandmarks(const nlohmann::json& array) {
  std::vector<Landmark> out;
  for (const auto& l : array) {
    out.push_back({l.at("x").get<float>(), l.at("y").get<float>(), l.at("z").get<float>(),
                   l.at("visibility").get<float>(), l.at("presence").get<float>()});
  }
  return out;
}

std::optional<NormalizedRect> ReadRect(const nlohmann::json& j) {
  if (j.is_null()) return std::nullopt;
  return NormalizedRect{j.at("x_center").get<float>(), j.at("y_center").get<float>(),
                        j.at("width").get<float>(), j.at("height").get<float>(),
                        j.at("rotation").get<float>()};
}

// Hand landmarks carry no visibility or presence.
std::vector<Landmark> ReadHandLandmarks(const nlohmann::json& array) {
  std::vector<Landmark> out;
  if (array.is_null()) return out;
  for (const auto& l : array) {
    out.push_back({l.at("x").get<float>(), l.at("y").get<float>(), l.at("z").get<float>()});
  }
  return out;
}

ReferenceHand ReadHand(const nlohmann::json& j, const std::string& side) {
  ReferenceHand hand;
  hand.landmarks = ReadHandLandmarks(j.at(side + "_hand_landmarks"));
  hand.world_landmarks = ReadHandLandmarks(j.at(side + "_hand_world_landmarks"));
  const auto& steps = j.at(side + "_hand");
  if (steps.is_null()) return hand;
  hand.roi_from_pose = ReadRect(steps.value("roi_from_pose", nlohmann::json()));
  hand.roi_from_recrop = ReadRect(steps.value("roi_from_recrop", nlohmann::json()));
  hand.tracking_roi = ReadRect(steps.value("tracking_roi", nlohmann::json()));
  if (const auto it = steps.find("presence_score"); it != steps.end() && !it->is_null()) {
    hand.presence = it->get<float>();
  }
  return hand;
}

// FIPS 180-4 SHA-256, enough for hashing test images.
class Sha256 {
 public:
  void Update(const uint8_t* data, size_t n) {
    for (size_t i = 0; i < n; ++i) {
      block_[block_len_++] = data[i];
      if (block_len_ == 64) {
        Compress();
        block_len_ = 0;
      }
    }
    length_bits_ += 8ull * n;
  }
  std::string HexDigest() {
    const uint64_t bits = length_bits_;
    const uint8_t one = 0x80, zero = 0;
    Update(&one, 1);
    while (block_len_ != 56) Update(&zero, 1);
    for (int i = 7; i >= 0; --i) {
      const uint8_t b = static_cast<uint8_t>(bits >> (8 * i));
      Update(&b, 1);
    }
    std::string hex;
    char buf[9];
    for (uint32_t v : h_) {
      std::snprintf(buf, sizeof(buf), "%08x", v);
      hex += buf;
    }
    return hex;
  }

 private:
  static uint32_t Rotr(uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }
  void Compress() {
    static constexpr uint32_t k[64] = {
        0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4,
        0xab1c5ed5, 0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe,
        0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f,
        0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7,
        0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc,
        0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85, 0xa2bfe8a1, 0xa81a664b,
        0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116,
        0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
        0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7,
        0xc67178f2};
    uint32_t w[64];
    for (int i = 0; i < 16; ++i) {
      w[i] = (uint32_t(block_[4 * i]) << 24) | (uint32_t(block_[4 * i + 1]) << 16) |
             (uint32_t(block_[4 * i + 2]) << 8) | block_[4 * i + 3];
    }
    for (int i = 16; i < 64; ++i) {
      const uint32_t s0 = Rotr(w[i - 15], 7) ^ Rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
      const uint32_t s1 = Rotr(w[i - 2], 17) ^ Rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
      w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    uint32_t a = h_[0], b = h_[1], c = h_[2], d = h_[3], e = h_[4], f = h_[5], g = h_[6],
             h = h_[7];
    for (int i = 0; i < 64; ++i) {
      const uint32_t t1 = h + (Rotr(e, 6) ^ Rotr(e, 11) ^ Rotr(e, 25)) + ((e & f) ^ (~e & g)) +
                          k[i] + w[i];
      const uint32_t t2 = (Rotr(a, 2) ^ Rotr(a, 13) ^ Rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
      h = g; g = f; f = e; e = d + t1; d = c; c = b; b = a; a = t1 + t2;
    }
    h_[0] += a; h_[1] += b; h_[2] += c; h_[3] += d;
    h_[4] += e; h_[5] += f; h_[6] += g; h_[7] += h;
  }

  std::array<uint32_t, 8> h_ = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  std::array<uint8_t, 64> block_{};
  size_t block_len_ = 0;
  uint64_t length_bits_ = 0;
};

}  // namespace

std::string ReferenceDir() { return std::string(VNECT_DATA_DIR) + "/mediapipe_reference"; }

ReferenceFrame ReadReference(const std::string& path) {
  std::ifstream file(path);
  CHECK(file) << "cannot open " << path;
  const nlohmann::json j = nlohmann::json::parse(file);
  ReferenceFrame frame;
  frame.image = j.at("image").get<std::string>();
  frame.width = j.at("width").get<int>();
  frame.height = j.at("height").get<int>();
  frame.timestamp_ms = j.at("timestamp_ms").get<int64_t>();
  frame.detected = j.at("detected").get<bool>();
  frame.rgb_sha256 = j.at("rgb_sha256").get<std::string>();
  if (frame.detected) {
    frame.landmarks = ReadLandmarks(j.at("pose_landmarks"));
    frame.world_landmarks = ReadLandmarks(j.at("pose_world_landmarks"));
  }
  if (const auto& d = j.at("pose_detection"); !d.is_null()) {
    PoseDetection detection;
    detection.score = d.at("score").at(0).get<float>();
    const auto& box = d.at("relative_bounding_box");
    detection.x_min = box.at("xmin").get<float>();
    detection.y_min = box.at("ymin").get<float>();
    detection.width = box.at("width").get<float>();
    detection.height = box.at("height").get<float>();
    for (int k = 0; k < 4; ++k) {
      const auto& kp = d.at("relative_keypoints").at(k);
      detection.keypoints[k] = {kp.at("x").get<float>(), kp.at("y").get<float>()};
    }
    frame.detection = detection;
  }
  frame.roi_from_detection = ReadRect(j.at("roi_from_detection"));
  frame.roi_from_landmarks = ReadRect(j.at("roi_from_landmarks"));
  if (j.contains("left_hand")) {
    frame.left_hand = ReadHand(j, "left");
    frame.right_hand = ReadHand(j, "right");
  }
  return frame;
}

FfmpegFrames::FfmpegFrames(const std::string& path, int width, int height)
    : width_(width), height_(height) {
  const std::string command = "ffmpeg -v error -i '" + path + "' -f rawvideo -pix_fmt bgr24 -";
  pipe_ = popen(command.c_str(), "r");
}

FfmpegFrames::~FfmpegFrames() {
  if (pipe_) pclose(pipe_);
}

bool FfmpegFrames::Read(cv::Mat* frame) {
  if (!pipe_) return false;
  frame->create(height_, width_, CV_8UC3);
  return std::fread(frame->data, 1, frame->total() * 3, pipe_) == frame->total() * 3;
}

std::string RgbSha256(const cv::Mat& bgr) {
  CHECK_EQ(bgr.type(), CV_8UC3);
  Sha256 sha;
  std::vector<uint8_t> row(bgr.cols * 3);
  for (int y = 0; y < bgr.rows; ++y) {
    const uint8_t* p = bgr.ptr<uint8_t>(y);
    for (int x = 0; x < bgr.cols; ++x) {
      row[3 * x] = p[3 * x + 2];
      row[3 * x + 1] = p[3 * x + 1];
      row[3 * x + 2] = p[3 * x];
    }
    sha.Update(row.data(), row.size());
  }
  return sha.HexDigest();
}

}  // namespace vnect::blazepose::testing
