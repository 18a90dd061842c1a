#include "vnect/io/jsonl.h"

#include <cmath>
#include <string_view>
#include <string>
#include <utility>

namespace vnect::jsonl {
namespace {

// How deep a line's values may nest.
constexpr int kMaxNestingDepth = 16;

// The length of a bare NaN or infinity word (optionally negative) at the start of `text`, or 0.
size_t NonFiniteWordLength(std::string_view text) {
  const size_t sign = !text.empty() && text[0] == '-' ? 1 : 0;
  for (std::string_view word : {"NaN", "nan", "Infinity", "inf"}) {
    if (text.substr(sign, word.size()) == word) return sign + word.size();
  }
  return 0;
}

// `line` with every bare NaN / Infinity that stands where a JSON value would (after '[', ',' or
// ':', before ']', ',' or '}', outside strings) put in quotes. One pass over the line: a
// std::regex did this before and recursed once per character, so a long line overflowed the
// stack.
std::string QuoteNonFiniteWords(std::string_view line) {
  std::string out;
  out.reserve(line.size() + 16);
  bool in_string = false;
  char last = '\0';  // The last character outside strings that is not white space.
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < line.size()) {
        out += line[++i];
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (last == '[' || last == ',' || last == ':') {
      if (const size_t length = NonFiniteWordLength(line.substr(i)); length > 0) {
        const size_t next = line.find_first_not_of(" \t", i + length);
        if (next != std::string_view::npos && std::string_view("],}").find(line[next]) !=
                                                     std::string_view::npos) {
          out.append("\"").append(line.substr(i, length)).append("\"");
          i += length - 1;
          last = '"';
          continue;
        }
      }
    }
    if (c == '"') in_string = true;
    if (c != ' ' && c != '\t') last = c;
    out += c;
  }
  return out;
}

bool IsNonFiniteWord(const std::string& s) {
  const std::string_view word = !s.empty() && s[0] == '-' ? std::string_view(s).substr(1) : s;
  return word == "NaN" || word == "nan" || word == "Infinity" || word == "inf";
}

}  // namespace

Status FieldError(const Location& where, std::string_view field, std::string_view what) {
  return InvalidArgumentError(where.file + ":" + std::to_string(where.line) + ": field '" +
                              std::string(field) + "': " + std::string(what));
}

StatusOr<LineReader> LineReader::Open(const std::string& path) {
  auto in = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!in->is_open()) return NotFoundError("cannot open '" + path + "' for reading");
  return LineReader(std::move(in), path);
}

LineReader::LineReader(std::unique_ptr<std::ifstream> in, std::string path) : in_(std::move(in)) {
  location_.file = std::move(path);
}

StatusOr<std::optional<nlohmann::json>> LineReader::Next() {
  std::string text;
  while (std::getline(*in_, text)) {
    ++location_.line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.find_first_not_of(" \t") == std::string::npos) continue;
    // nlohmann parses without recursion, but copying, comparing and printing a value recurse once
    // per level, so a line of 10^5 '[' would overflow the stack in an error message; deeper
    // values than the formats have (3 levels) are cut off while parsing and refused.
    bool too_deep = false;
    const nlohmann::json::parser_callback_t depth_limit =
        [&too_deep](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
          too_deep = too_deep || depth > kMaxNestingDepth;
          return !too_deep;
        };
    // nlohmann reports syntax errors by exception only; they are caught here and nowhere else.
    nlohmann::json value;
    try {
      value = nlohmann::json::parse(text, depth_limit);
    } catch (const nlohmann::json::exception& e) {
      // Writers such as Python's json module emit bare NaN / Infinity, which are not JSON. Quote
      // them and parse again, so that the field check can say which field is not finite.
      const std::string quoted = QuoteNonFiniteWords(text);
      value = nlohmann::json::parse(quoted, depth_limit, /*allow_exceptions=*/false);
      if (quoted == text || value.is_discarded()) {
        return InvalidArgumentError(location_.file + ":" + std::to_string(location_.line) +
                                    ": not valid JSON (" + e.what() + ")");
      }
    }
    if (too_deep) {
      return InvalidArgumentError(location_.file + ":" + std::to_string(location_.line) +
                                  ": values nested deeper than " +
                                  std::to_string(kMaxNestingDepth) + " levels");
    }
    if (!value.is_object()) {
      return InvalidArgumentError(location_.file + ":" + std::to_string(location_.line) +
                                  ": expected a JSON object per line, got " + value.type_name());
    }
    return std::optional<nlohmann::json>(std::move(value));
  }
  if (in_->bad()) return DataLossError("error reading '" + location_.file + "'");
  return std::optional<nlohmann::json>();
}

Status OrderCheck::Check(const Location& where, int64_t frame, int64_t timestamp_us) {
  if (previous_frame_.has_value()) {
    if (frame <= *previous_frame_) {
      return FieldError(where, "frame",
                        std::to_string(frame) + " does not increase (previous line had " +
                            std::to_string(*previous_frame_) + ")");
    }
    if (timestamp_us <= previous_timestamp_us_) {
      return FieldError(where, "timestamp_us",
                        std::to_string(timestamp_us) + " does not increase (previous line had " +
                            std::to_string(previous_timestamp_us_) + ")");
    }
  }
  previous_frame_ = frame;
  previous_timestamp_us_ = timestamp_us;
  return OkStatus();
}

StatusOr<int64_t> GetInt(const nlohmann::json& object, const char* key, const Location& where) {
  const auto it = object.find(key);
  if (it == object.end()) return FieldError(where, key, "missing");
  if (!it->is_number_integer()) {
    return FieldError(where, key, std::string("expected an integer, got ") + it->dump());
  }
  return it->get<int64_t>();
}

StatusOr<double> GetFiniteDouble(const nlohmann::json& value, const std::string& field,
                                 const Location& where) {
  // NaN and ±inf are not JSON; writers that emit them produce null or the bare words, which the
  // parser rejects or which arrive here as non-numbers.
  if (value.is_string() && IsNonFiniteWord(value.get<std::string>())) {
    return FieldError(where, field, "not a finite number (" + value.get<std::string>() + ")");
  }
  if (!value.is_number()) return FieldError(where, field, "expected a number, got " + value.dump());
  const double v = value.get<double>();
  if (!std::isfinite(v)) return FieldError(where, field, "not a finite number");
  return v;
}

template <int Dims>
StatusOr<Eigen::Matrix<double, Dims, 1>> GetVector(const nlohmann::json& value,
                                                   const std::string& field,
                                                   const Location& where) {
  if (!value.is_array() || value.size() != Dims) {
    return FieldError(where, field,
                      "expected an array of " + std::to_string(Dims) + " numbers, got " +
                          (value.is_array() ? std::to_string(value.size()) + " values"
                                            : std::string(value.type_name())));
  }
  Eigen::Matrix<double, Dims, 1> out;
  for (int i = 0; i < Dims; ++i) {
    VNECT_ASSIGN_OR_RETURN(out[i],
                           GetFiniteDouble(value[i], field + "[" + std::to_string(i) + "]", where));
  }
  return out;
}

template <int Dims>
StatusOr<std::array<Eigen::Matrix<double, Dims, 1>, kNumJoints>> GetJointArray(
    const nlohmann::json& object, const char* key, const Location& where) {
  const auto it = object.find(key);
  if (it == object.end()) return FieldError(where, key, "missing");
  if (!it->is_array()) return FieldError(where, key, "expected an array of joints");
  if (it->size() != kNumJoints) {
    return FieldError(
        where, key,
        "expected " + std::to_string(kNumJoints) + " joints, got " + std::to_string(it->size()));
  }
  std::array<Eigen::Matrix<double, Dims, 1>, kNumJoints> out;
  for (int j = 0; j < kNumJoints; ++j) {
    VNECT_ASSIGN_OR_RETURN(
        out[j], GetVector<Dims>((*it)[j], std::string(key) + "[" + std::to_string(j) + "]", where));
  }
  return out;
}

template StatusOr<Eigen::Matrix<double, 2, 1>> GetVector<2>(const nlohmann::json&,
                                                            const std::string&, const Location&);
template StatusOr<Eigen::Matrix<double, 3, 1>> GetVector<3>(const nlohmann::json&,
                                                            const std::string&, const Location&);
template StatusOr<Eigen::Matrix<double, 4, 1>> GetVector<4>(const nlohmann::json&,
                                                            const std::string&, const Location&);
template StatusOr<std::array<Eigen::Matrix<double, 3, 1>, kNumJoints>> GetJointArray<3>(
    const nlohmann::json&, const char*, const Location&);
template StatusOr<std::array<Eigen::Matrix<double, 4, 1>, kNumJoints>> GetJointArray<4>(
    const nlohmann::json&, const char*, const Location&);

double Round(double value, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(value * scale) / scale;
}

}  // namespace vnect::jsonl
