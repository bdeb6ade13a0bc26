# Stage 1: build the kernel with CMake, so the main job starts from a fresh clone.
import os


rule build_kernel:
    input:
        kernel_sources(),
    output:
        "build/bin/shearcell",
    log:
        "logs/build/kernel.log",
    benchmark:
        "results/benchmarks/build_kernel/kernel.tsv"
    # not workflow.cores: under --cluster without --cores it is unset and stops the workflow;
    # locally Snakemake caps this at --cores, on a cluster it is the job's --cpus-per-task
    threads: min(os.cpu_count() or 1, 8)
    resources:
        mem_mb=2000,
        runtime=30,
    shell:
        # Only the shearcell target: the kernel's unit tests are ctest's business, not the DAG's.
        "(cmake -S . -B build -DCMAKE_BUILD_TYPE=Release"
        " && cmake --build build -j{threads} --target shearcell) > {log} 2>&1"
