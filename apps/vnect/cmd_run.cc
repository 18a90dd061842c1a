// `vnect run`: the real-time pipeline from a camera, video, image sequence or stream to a
// stable 3D skeleton, written as pose lines, BVH and an overlay video, or shown live.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "command_registry.h"
#include "hand_model_option.h"
#include "height_from_floor_option.h"
#include "vnect/pipeline/run_job.h"
#include "vnect/regressor/hands/hand_landmarker.h"
#include "vnect/stream/vmc_sender.h"

namespace vnect::app {
namespace {

std::atomic<RunJob*> g_running_job{nullptr};
std::atomic<int> g_stop_signal{0};

// SIGINT/SIGTERM: the run stops after the frames in flight and finishes its outputs (the BVH and
// overlay hold every frame written). A second signal while that is under way ends the process at
// once (the outputs' temporaries are then left, never a partial file under a final name).
void OnInterrupt(int signal_number) {
  if (g_stop_signal.exchange(signal_number) != 0) {
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
    return;
  }
  if (RunJob* job = g_running_job.load()) job->RequestStop();
}

// One line on stderr, redrawn at most every 100 ms: a bar for files, a counter for live sources.
class ProgressLine {
 public:
  ProgressLine(bool enabled, int64_t expected_frames)
      : enabled_(enabled), expected_(expected_frames), start_(std::chrono::steady_clock::now()) {}

  void Update(int64_t frames, int64_t tracked, int64_t dropped) {
    if (!enabled_) return;
    auto now = std::chrono::steady_clock::now();
    if (frames != expected_ && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    double seconds = std::chrono::duration<double>(now - start_).count();
    double fps = seconds > 0 ? frames / seconds : 0.0;
    if (expected_ > 0) {
      constexpr int kWidth = 30;
      int filled = static_cast<int>(kWidth * std::min<int64_t>(frames, expected_) / expected_);
      std::string bar(filled, '#');
      bar.resize(kWidth, '.');
      std::fprintf(stderr, "\r[%s] %lld/%lld frames, %lld tracked, %.1f frames/s ", bar.c_str(),
                   static_cast<long long>(frames), static_cast<long long>(expected_),
                   static_cast<long long>(tracked), fps);
    } else {
      std::fprintf(stderr, "\r%lld frames, %lld tracked, %lld dropped, %.1f frames/s (Ctrl-C stops) ",
                   static_cast<long long>(frames), static_cast<long long>(tracked),
                   static_cast<long long>(dropped), fps);
    }
    std::fflush(stderr);
    drawn_ = true;
  }

  void End() {
    if (drawn_) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_;
  int64_t expected_;
  std::chrono::steady_clock::time_point start_, last_;
  bool drawn_ = false;
};

int RunRun(int argc, char** argv) {
  CLI::App app{"Track a person's 3D skeleton in a video, camera, image sequence or stream."};
  RunJobOptions options;
  app.add_option("--input", options.input,
                 "VIDEO file, CAMERA index (0 = /dev/video0), image FOLDER, GLOB ('dir/*.png', "
                 "quoted) or URL (rtsp://, http://)")
      ->required();
  app.add_option("--model", options.model,
                 "pose network: lite | full | heavy (BlazePose GHUM) or vnect:DESC.json")
      ->capture_default_str();
  app.add_option("--model-dir", options.regressor.model_dir,
                 "folder with the BlazePose .tflite models (default: $VNECT_MODEL_DIR or the "
                 "source tree's models/)");
  app.add_option("--threads", options.regressor.num_threads, "inference threads")
      ->capture_default_str();
  auto* hands_flag =
      app.add_flag("--hands", options.regressor.hands,
                   "also find the hands (MediaPipe Holistic's hand path: 21 landmarks per hand in "
                   "the pose lines; BlazePose models only)");
  std::string hand_model;
  AddHandModelOption(app, hands_flag, &hand_model);
  app.add_option("--max-people", options.max_people,
                 "follow up to N people at once (BlazePose), each with their own id and skeleton; "
                 "above 1 the outputs take their several-people forms (docs/data_formats.md)")
      ->capture_default_str();
  auto* camera = app.add_option("--camera", options.camera_path,
                                "OpenCV calibration YAML/XML (camera_matrix, image size; "
                                "optional floor: a known floor)");
  app.add_option("--fov-deg", options.vertical_fov_deg,
                 "vertical field of view when there is no --camera (paper §4.2: 54)")
      ->capture_default_str()
      ->excludes(camera);
  app.add_option("--person-height-mm", options.person_height_mm, "the person's height, mm")
      ->capture_default_str();
  app.add_option("--calibration-frames", options.calibration_frames,
                 "average the skeleton's bone lengths over the first N tracked frames (0 = "
                 "default proportions)")
      ->capture_default_str();
  std::string lower_body = fitting::LowerBodyPoseName(options.pose_prior.lower_body);
  app.add_option("--lower-body", lower_body,
                 "pose that holds legs the network does not see (a desk, the frame's edge): "
                 "stand, sit, or free (fit the network's guess)")
      ->capture_default_str();
  app.add_option("--json", options.outputs.json_path, "write pose lines (JSON Lines) here");
  app.add_option("--bvh", options.outputs.bvh_path, "write the skeleton's motion as BVH here");
  std::string bvh_frame = "world";
  app.add_option("--bvh-frame", bvh_frame,
                 "world: the BVH stands on the estimated floor (Y up); camera: in the camera's frame")
      ->check(CLI::IsMember({"world", "camera"}))
      ->capture_default_str();
  app.add_option("--gltf", options.outputs.gltf_path,
                 "write the motion as binary glTF (.glb) with a skinned mannequin here");
  app.add_option("--vrma", options.outputs.vrma_path,
                 "write the motion as VRM Animation (.vrma) here, for any VRM 1.0 avatar");
  app.add_option("--camera-height-mm", options.camera_height_mm,
                 "the camera's height above the floor, mm (with --camera-pitch-deg: a known floor)");
  app.add_option("--camera-pitch-deg", options.camera_pitch_deg,
                 "the camera's downward pitch, degrees (0 = level)");
  AddHeightFromFloorFlag(app, &options.height_from_floor);
  app.add_flag("--lock-feet,!--no-lock-feet", options.lock_feet,
               "hold planted feet on the floor (the default: feet on the grid, at a little leg "
               "jitter); --no-lock-feet: leave them where the filters put them");
  app.add_option("--overlay", options.outputs.overlay_path,
                 "write a video with the 2D skeleton and a 3D view here (.mp4, .avi, .mkv)");
  app.add_flag("--display", options.outputs.display, "show the overlay live in a window");
  std::string vmc_address;
  app.add_option("--vmc", vmc_address,
                 "stream to a VMC receiver (VSeeFace, VMagicMirror, EVMC4U...) at [HOST:]PORT, "
                 "e.g. 39539 or 127.0.0.1:39539");
  std::string vmc_frame = "world";
  app.add_option("--vmc-frame", vmc_frame,
                 "world: VMC's root stands on the estimated floor once it is known (Y up); camera: "
                 "in the camera's frame")
      ->check(CLI::IsMember({"world", "camera"}))
      ->capture_default_str();
  app.add_option("--vmc-person", options.outputs.vmc_person,
                 "with --max-people above 1: the id --vmc streams (default: the lowest id in view)");
  int websocket_port = -1;
  app.add_option("--websocket", websocket_port,
                 "serve pose lines to WebSocket clients on this port (tools/web/viewer.html)");
  std::string websocket_host = "127.0.0.1";
  app.add_option("--websocket-host", websocket_host,
                 "address the WebSocket server listens on (0.0.0.0 for every interface)")
      ->capture_default_str();
  app.add_option("--start", options.source.start_frame, "skip this many frames first")
      ->capture_default_str();
  app.add_option("--max-frames", options.source.max_frames, "stop after this many frames (-1: all)")
      ->capture_default_str();
  app.add_option("--fps", options.source.fallback_fps,
                 "frame rate of image sequences (and of videos that state none)")
      ->capture_default_str();
  std::string smoothing = "smooth";
  app.add_option("--smoothing", smoothing,
                 "smooth (default: jitter >= 3x below the raw network output, ~1.6 frames of lag) "
                 "or responsive (~0.6 frames of lag, about 2x steadier than raw)")
      ->capture_default_str();
  app.add_flag("--realtime", options.source.realtime,
               "play a file or image sequence at its frame rate, dropping frames when behind "
               "(as a camera would), e.g. to replay a recording into --vmc or --websocket");
  app.add_flag("--reconnect", options.source.reconnect,
               "when a camera or stream stops delivering (unplugged, network lost or stalled 5 s), "
               "reopen it with a growing pause (0.25 s to 8 s) until it is back or Ctrl-C");
  bool quiet = false;
  app.add_flag("--quiet", quiet, "no progress line and no summary");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  options.regressor.hand_model = *hands::HandLandmarkModelFromName(hand_model);
  options.outputs.bvh_floor_frame = bvh_frame == "world";
  options.outputs.vmc_floor_frame = vmc_frame == "world";
  auto parsed_smoothing = ParseSmoothing(smoothing);
  if (!parsed_smoothing.ok()) {
    std::fprintf(stderr, "vnect run: %s\n", parsed_smoothing.status().ToString().c_str());
    return 2;
  }
  options.smoothing = *parsed_smoothing;
  auto parsed_lower_body = fitting::ParseLowerBodyPose(lower_body);
  if (!parsed_lower_body.ok()) {
    std::fprintf(stderr, "vnect run: %s\n", parsed_lower_body.status().ToString().c_str());
    return 2;
  }
  options.pose_prior.lower_body = *parsed_lower_body;
  if (!vmc_address.empty()) {
    auto vmc = ParseVmcAddress(vmc_address);
    if (!vmc.ok()) {
      std::fprintf(stderr, "vnect run: %s\n", vmc.status().ToString().c_str());
      return 2;
    }
    options.outputs.vmc = *vmc;
  }
  if (websocket_port >= 0) {
    options.outputs.websocket = WebSocketServerOptions{.host = websocket_host, .port = websocket_port};
  }
  // From here on a signal stops the run rather than killing the process: Create() already makes the
  // outputs' temporaries, which a killed process would leave behind.
  std::signal(SIGINT, OnInterrupt);
  std::signal(SIGTERM, OnInterrupt);
  auto job = RunJob::Create(options);
  if (!job.ok()) {
    std::fprintf(stderr, "vnect run: %s\n", job.status().ToString().c_str());
    return 1;
  }
  if (!options.outputs.HasOutput()) {
    std::fprintf(stderr,
                 "vnect run: note: no --json, --bvh, --overlay or --display: only the summary "
                 "is printed\n");
  }
  ProgressLine progress(!quiet && ::isatty(STDERR_FILENO), (*job)->source().expected_frames());
  g_running_job.store(job->get());
  // A signal during Create() (loading the networks) had no job to stop.
  if (g_stop_signal.load() != 0) (*job)->RequestStop();
  PipelineSummary summary;
  Status status = (*job)->Run(
      [&](const FrameResult&, const PipelineSummary& so_far) {
        progress.Update(so_far.frames, so_far.tracked_frames, so_far.dropped_frames);
      },
      &summary);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  g_running_job.store(nullptr);
  progress.End();
  if (const int signal_number = g_stop_signal.load(); signal_number != 0) {
    std::fprintf(stderr, "vnect run: stopped by %s after %lld frames\n",
                 signal_number == SIGINT ? "SIGINT" : "SIGTERM",
                 static_cast<long long>(summary.frames));
  }
  // The summary also after an error: the frames before it were processed and are in the outputs.
  if (!quiet && summary.frames > 0) {
    std::fprintf(stderr, "%s: %s\n%s", (*job)->source().description().c_str(),
                 (*job)->regressor_name().c_str(), summary.Report().c_str());
    for (const std::string& line : (*job)->outputs_report()) {
      std::fprintf(stderr, "%s\n", line.c_str());
    }
  }
  if (!status.ok()) {
    std::fprintf(stderr, "vnect run: %s\n", status.ToString().c_str());
    const std::vector<std::string> written = (*job)->written_files();
    if (written.empty()) {
      std::fprintf(stderr, "(after %lld frames; no output file was written)\n",
                   static_cast<long long>(summary.frames));
    }
    for (const std::string& path : written) {
      std::fprintf(stderr, "wrote %s with the %lld frames before the error\n", path.c_str(),
                   static_cast<long long>(summary.frames));
    }
    return 1;
  }
  if (!quiet) {
    for (const std::string& path : (*job)->written_files()) {
      std::fprintf(stderr, "wrote %s\n", path.c_str());
    }
  }
  return 0;
}

}  // namespace

VNECT_REGISTER_COMMAND("run", "track a 3D skeleton in a video, camera, images or stream", RunRun);

}  // namespace vnect::app
