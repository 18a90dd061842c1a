// `vnect infer --model FILE.tflite --input IN.f32 --out-dir DIR`: runs one TFLite model on raw
// float32 tensors and writes every output tensor as DIR/<tensor name>.f32.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "command_registry.h"
#include "vnect/infer/interpreter.h"

namespace vnect::app {
namespace {

// Reads a whole raw little-endian float32 file.
StatusOr<std::vector<float>> ReadFloatFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file) return NotFoundError("cannot open input '" + path + "'");
  const std::streamoff bytes = file.tellg();
  if (bytes % static_cast<std::streamoff>(sizeof(float)) != 0) {
    return InvalidArgumentError("input '" + path + "' has " + std::to_string(bytes) +
                                " bytes, not a whole number of float32 values");
  }
  std::vector<float> values(static_cast<size_t>(bytes) / sizeof(float));
  file.seekg(0);
  if (!file.read(reinterpret_cast<char*>(values.data()), bytes)) {
    return DataLossError("error reading input '" + path + "'");
  }
  return values;
}

// Tensor names may hold '/' or ':'; anything but [A-Za-z0-9._-] becomes '_' in the file name.
std::string FileNameFor(const std::string& tensor_name) {
  std::string name = tensor_name.empty() ? "output" : tensor_name;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-') c = '_';
  }
  return name + ".f32";
}

Status Run(const std::string& model_path, const std::vector<std::string>& input_paths,
           const std::string& out_dir, const infer::InterpreterOptions& options) {
  VNECT_ASSIGN_OR_RETURN(std::unique_ptr<infer::Interpreter> interpreter,
                         infer::Interpreter::Create(model_path, options));
  if (input_paths.size() != interpreter->inputs().size()) {
    return InvalidArgumentError("the model has " + std::to_string(interpreter->inputs().size()) +
                                " inputs; pass one --input file for each");
  }
  for (size_t i = 0; i < input_paths.size(); ++i) {
    VNECT_ASSIGN_OR_RETURN(std::vector<float> values, ReadFloatFile(input_paths[i]));
    VNECT_RETURN_IF_ERROR(interpreter->SetInput(static_cast<int>(i), values)
                              .WithContext("input file '" + input_paths[i] + "' (" +
                                           std::to_string(values.size() * sizeof(float)) +
                                           " bytes)"));
  }
  VNECT_RETURN_IF_ERROR(interpreter->Invoke());
  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error) return UnavailableError("cannot create '" + out_dir + "': " + error.message());
  for (size_t o = 0; o < interpreter->outputs().size(); ++o) {
    const infer::TensorInfo& info = interpreter->outputs()[o];
    const std::string path = out_dir + "/" + FileNameFor(info.name);
    std::ofstream file(path, std::ios::binary);
    file.write(reinterpret_cast<const char*>(interpreter->output_data(static_cast<int>(o))),
               static_cast<std::streamsize>(info.num_elements() * sizeof(float)));
    if (!file) return UnavailableError("cannot write '" + path + "'");
    std::printf("%s  %zu floats\n", path.c_str(), info.num_elements());
  }
  return OkStatus();
}

int RunInfer(int argc, char** argv) {
  CLI::App app("Run a TFLite model on raw little-endian float32 input tensors.");
  std::string model_path;
  std::vector<std::string> input_paths;
  std::string out_dir;
  infer::InterpreterOptions options;
  app.add_option("--model", model_path, "TFLite model file")->required();
  app.add_option("--input", input_paths,
                 "raw float32 file per model input, NHWC, in the model's input order")
      ->required();
  app.add_option("--out-dir", out_dir, "directory for <output tensor name>.f32 files")->required();
  app.add_option("--threads", options.num_threads, "worker threads (XNNPACK)");
  app.add_flag("--reference", options.use_reference, "use the slow reference ops, not XNNPACK");
  CLI11_PARSE(app, argc, argv);

  const Status status = Run(model_path, input_paths, out_dir, options);
  if (!status.ok()) {
    std::fprintf(stderr, "vnect infer: %s\n", status.ToString().c_str());
    return 1;
  }
  return 0;
}

}  // namespace

VNECT_REGISTER_COMMAND("infer", "run a TFLite model on raw float32 tensors", RunInfer);

}  // namespace vnect::app
