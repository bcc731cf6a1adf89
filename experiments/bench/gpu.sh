#!/usr/bin/env bash
# The GPU checks and figures in one short run (for a machine with a CUDA device):
#   bash experiments/bench/gpu.sh [out_dir]
# 1. the gpu-marked tests (CUDA paths of the simulator, buffer, learner, the CUDA-graph update);
# 2. gradient updates per second on CUDA, eager and CUDA graph, at several batch sizes;
# 3. env-steps per second on CUDA against N;
# 4. learner-updates per second of a study (seeds=[...]: S learners stacked) for S = 1 ... 256,
#    eager and CUDA graph, and a short study run on CUDA.
# Each result goes to out_dir (default runs/gpu) as a text file; paste the tables into
# docs/performance.md with the device name, the date and these commands.
set -euo pipefail
out="${1:-runs/gpu}"
mkdir -p "$out"
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv | tee "$out/device.txt"
python -m pytest -m gpu -q -p no:cacheprovider 2>&1 | tee "$out/gpu-tests.txt"
python experiments/bench/updates.py --device cuda --rounds 10 --updates 100 --batch-sizes 64 128 256 1024 \
  2>&1 | tee "$out/updates-cuda.txt"
python experiments/bench/env_steps.py --device cuda --sizes 1024 16384 65536 262144 --steps 20 --repeats 5 \
  2>&1 | tee "$out/env-steps-cuda.txt"
python experiments/bench/study_updates.py --device cuda --learners 1 4 16 64 256 --graph --rounds 5 --updates 20 \
  2>&1 | tee "$out/study-updates-cuda.txt"
python -m etsac.train scenario=static2d "seeds=[0,1,2,3]" device=cuda agent.cuda_graph=true total_steps=3000 \
  agent.learning_starts=1000 progress=false hydra.run.dir="$out/study-run" 2>&1 | tail -3 | tee "$out/study-run.txt"
