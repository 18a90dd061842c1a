#include "vnect/output/people_bvh_sink.h"

#include <filesystem>

#include "vnect/output/single_person.h"

namespace vnect {

std::string PersonPath(const std::string& path, int id) {
  std::filesystem::path person(path);
  const std::string extension = person.extension().string();
  person.replace_extension("." + std::to_string(id) + extension);
  return person.string();
}

StatusOr<std::unique_ptr<PeopleBvhSink>> PeopleBvhSink::Open(const std::string& path,
                                                             const StreamInfo& stream,
                                                             bool floor_frame) {
  // What a person's file will need, checked before the first frame: a writable folder.
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::error_code error;
  if (!folder.empty() && !std::filesystem::is_directory(folder, error)) {
    return NotFoundError("--bvh '" + path + "': folder '" + folder.string() + "' does not exist");
  }
  return std::unique_ptr<PeopleBvhSink>(new PeopleBvhSink(path, stream, floor_frame));
}

Status PeopleBvhSink::Write(const FrameResult& result) {
  for (const PersonResult& person : result.people) {
    if (people_.count(person.track_id) > 0) continue;
    VNECT_ASSIGN_OR_RETURN(people_[person.track_id],
                           BvhSink::Open(PersonPath(path_, person.track_id), stream_, floor_frame_));
  }
  for (auto& [id, sink] : people_) {
    VNECT_RETURN_IF_ERROR(sink->Write(FrameWithOnly(result, PersonWithId(result, id))));
  }
  return OkStatus();
}

Status PeopleBvhSink::Finish() {
  if (people_.empty()) {
    return FailedPreconditionError("--bvh " + path_ +
                                   ": nobody was in view, so no person's BVH was written");
  }
  Status first;
  for (auto& [id, sink] : people_) {
    const Status status = sink->Finish();
    if (first.ok()) first = status;
  }
  return first;
}

std::vector<std::string> PeopleBvhSink::files() const {
  std::vector<std::string> files;
  for (const auto& [id, sink] : people_) {
    for (const std::string& file : sink->files()) files.push_back(file);
  }
  return files;
}

}  // namespace vnect
