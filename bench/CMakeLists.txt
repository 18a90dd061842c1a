# Benchmarks of `vnect run`'s own stages and the end-to-end run (docs/run.md has the numbers).
vnect_benchmark(video_benchmark SOURCES video_benchmark.cc DEPS vnect_video)
vnect_benchmark(run_benchmark SOURCES run_benchmark.cc DEPS vnect_pipeline)
vnect_benchmark(people_benchmark SOURCES people_benchmark.cc DEPS vnect_pipeline)
