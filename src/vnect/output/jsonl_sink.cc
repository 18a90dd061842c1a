#include "vnect/output/jsonl_sink.h"

#include "vnect/output/people_line.h"
#include "vnect/output/single_person.h"

namespace vnect {

StatusOr<std::unique_ptr<JsonlSink>> JsonlSink::Open(const std::string& path,
                                                     bool several_people) {
  VNECT_ASSIGN_OR_RETURN(AtomicOutputFile file, AtomicOutputFile::Open(path));
  return std::unique_ptr<JsonlSink>(new JsonlSink(std::move(file), several_people));
}

Status JsonlSink::Write(const FrameResult& result) {
  if (several_people_) {
    file_.stream() << PeopleLineJson(result).dump() << '\n';
  } else {
    file_.stream() << SinglePersonPoseLine(result).dump() << '\n';
  }
  return file_.WriteStatus().WithContext("--json");
}

Status JsonlSink::Finish() {
  VNECT_RETURN_IF_ERROR(file_.Commit().WithContext("--json"));
  committed_ = true;
  return OkStatus();
}

std::vector<std::string> JsonlSink::files() const {
  if (!committed_) return {};
  return {file_.path()};
}

}  // namespace vnect
