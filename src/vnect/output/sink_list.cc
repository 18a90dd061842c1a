#include "vnect/output/sink_list.h"

namespace vnect {

Status SinkList::Write(const FrameResult& result) {
  failed_.resize(sinks_.size(), false);
  for (size_t i = 0; i < sinks_.size(); ++i) {
    if (failed_[i]) continue;
    Status status = sinks_[i]->Write(result);
    if (!status.ok()) {
      failed_[i] = true;
      return status;
    }
  }
  return OkStatus();
}

Status SinkList::Finish() {
  failed_.resize(sinks_.size(), false);
  Status first_error;
  for (size_t i = 0; i < sinks_.size(); ++i) {
    if (failed_[i]) continue;
    Status status = sinks_[i]->Finish();
    if (!status.ok() && first_error.ok()) first_error = status;
  }
  return first_error;
}

std::vector<std::string> SinkList::files() const {
  std::vector<std::string> files;
  for (const auto& sink : sinks_) {
    for (std::string& file : sink->files()) files.push_back(std::move(file));
  }
  return files;
}

std::vector<std::string> SinkList::report() const {
  std::vector<std::string> lines;
  for (const auto& sink : sinks_) {
    for (std::string& line : sink->report()) lines.push_back(std::move(line));
  }
  return lines;
}

bool SinkList::quit_requested() const {
  for (const auto& sink : sinks_) {
    if (sink->quit_requested()) return true;
  }
  return false;
}

}  // namespace vnect
