#include "vnect/output/people_line.h"

#include <algorithm>
#include <vector>

#include "vnect/output/single_person.h"

namespace vnect {

nlohmann::json PeopleLineJson(const FrameResult& result) {
  std::vector<const PersonResult*> people;
  for (const PersonResult& person : result.people) people.push_back(&person);
  std::sort(people.begin(), people.end(),
            [](const PersonResult* a, const PersonResult* b) { return a->track_id < b->track_id; });
  nlohmann::json line;
  line["frame"] = result.frame.index;
  line["timestamp_us"] = result.frame.timestamp_us;
  line["people"] = nlohmann::json::array();
  for (const PersonResult* person : people) {
    nlohmann::json fields = PersonPoseLine(result, person);
    fields.erase("frame");
    fields.erase("timestamp_us");
    fields["id"] = person->track_id;
    line["people"].push_back(std::move(fields));
  }
  return line;
}

}  // namespace vnect
