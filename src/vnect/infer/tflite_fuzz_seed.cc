// Writes the fuzzer's seed: the every-op test model (test_model_builder.h) as a .tflite file.
#include <cstdio>
#include <fstream>

#include "vnect/infer/test_model_builder.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT.tflite\n", argv[0]);
    return 2;
  }
  const std::vector<uint8_t> bytes = vnect::infer::testing::EveryOpModel().Build();
  std::ofstream file(argv[1], std::ios::binary);
  file.write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  if (!file) {
    std::fprintf(stderr, "cannot write %s\n", argv[1]);
    return 1;
  }
  return 0;
}
