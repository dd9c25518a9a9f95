#!/usr/bin/python3
"""The Python module's cost against the C++ it wraps (issue 14's goals).

1. One Env.step on the paper plant against ClosedLoop::step(u)
   (build/closed_loop_bench): an episode of scenarios/paper_depth_keeping.yaml,
   reset + 1000 steps replaying its built-in controller's commands, timed
   whole; the medians over the repetitions, divided by the steps.
2. A 100 s MuJoCo episode of scenarios/dolphin_sea_state_3.yaml stepped from
   Python (Env built, reset and stepped with the commands `auvdive run`
   logged) against `auvdive run` of the same scenario (wall time of the
   program, its files and figures included), repetitions interleaved; and
   auvdive.run of it with a Python callable replaying those commands and the
   run directory written (the same files as `auvdive run`). The Env does not
   run the scenario's PC-NMOL (its commands are replayed); `auvdive run` does.

Run from the source tree after building the module, the program and the
benchmark:

    PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py [--build build]
        [--repetitions 15] [--mujoco-repetitions 3]
"""
import argparse
import json
import pathlib
import statistics
import subprocess
import tempfile
import time

import auvdive

SOURCE = pathlib.Path(__file__).resolve().parents[1]
PAPER = str(SOURCE / "scenarios" / "paper_depth_keeping.yaml")
MUJOCO = str(SOURCE / "scenarios" / "dolphin_sea_state_3.yaml")


def cpp_episode_us(build, repetitions):
    out = subprocess.run(
        [str(build / "closed_loop_bench"), "--benchmark_filter=BM_ClosedLoopEpisodePaper",
         f"--benchmark_repetitions={repetitions}", "--benchmark_format=json"],
        check=True, capture_output=True, text=True).stdout
    runs = [b for b in json.loads(out)["benchmarks"] if b.get("run_type") == "iteration"]
    # microseconds per episode: wall clock, CPU time of the process
    return [b["real_time"] for b in runs], [b["cpu_time"] for b in runs]


def python_episode_us(env, commands, repetitions):
    wall, cpu = [], []
    for _ in range(repetitions):
        # several episodes per repetition, as Google Benchmark iterates
        episodes = 0
        start, start_cpu = time.perf_counter(), time.process_time()
        while True:
            env.reset()
            for u in commands:
                env.step(u)
            episodes += 1
            elapsed = time.perf_counter() - start
            if elapsed > 0.5:
                break
        wall.append(elapsed / episodes * 1e6)
        cpu.append((time.process_time() - start_cpu) / episodes * 1e6)
    return wall, cpu


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=str(SOURCE / "build"))
    ap.add_argument("--repetitions", type=int, default=15)
    ap.add_argument("--mujoco-repetitions", type=int, default=3)
    args = ap.parse_args()
    build = pathlib.Path(args.build)

    # 1. the step on the paper plant
    _, log = auvdive.run(PAPER)
    env = auvdive.Env(PAPER)
    steps = env.max_episode_steps
    commands = [(b, s) for b, s in zip(log["bow_cmd"][:steps], log["stern_cmd"][:steps])]
    cpp, py, cpp_cpu, py_cpu = [], [], [], []
    for _ in range(3):  # interleaved blocks, so that a change of load hits both
        w, c = cpp_episode_us(build, max(1, args.repetitions // 3))
        cpp, cpp_cpu = cpp + w, cpp_cpu + c
        w, c = python_episode_us(env, commands, max(1, args.repetitions // 3))
        py, py_cpu = py + w, py_cpu + c
    print(f"paper plant, one step (median of {len(cpp)} repetitions of episodes of {steps} "
          "steps):")
    for what, a, b in (("wall", cpp, py), ("CPU", cpp_cpu, py_cpu)):
        cpp_step, py_step = statistics.median(a) / steps, statistics.median(b) / steps
        print(f"  {what:4} C++ ClosedLoop::step(u) {cpp_step:7.3f} us, Python Env.step "
              f"{py_step:7.3f} us: {py_step - cpp_step:+7.3f} us (goal <= +5 us)")

    # 2. the 100 s MuJoCo episode
    cli, py_all, py_loop, py_run = [], [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        out = pathlib.Path(tmp) / "run"
        for _ in range(args.mujoco_repetitions):
            start = time.perf_counter()
            subprocess.run([str(build / "auvdive"), "run", MUJOCO, "--out", str(out), "--quiet"],
                           check=True)
            cli.append(time.perf_counter() - start)
            _, log = auvdive.load_run(str(out))
            start = time.perf_counter()
            env = auvdive.Env(MUJOCO)
            built = time.perf_counter()
            env.reset()
            for k in range(env.max_episode_steps):
                env.step((log["bow_cmd"][k], log["stern_cmd"][k]))
            end = time.perf_counter()
            env.close()
            py_all.append(end - start)
            py_loop.append(end - built)
            # the same files as auvdive run, the commands from a Python callable
            replay = iter(zip(log["bow_cmd"], log["stern_cmd"]))
            start = time.perf_counter()
            auvdive.run(MUJOCO, controller=lambda obs: next(replay),
                        out=str(pathlib.Path(tmp) / "py"))
            py_run.append(time.perf_counter() - start)
    c, p, pl, pr = (statistics.median(v) for v in (cli, py_all, py_loop, py_run))
    print(f"MuJoCo, 100 s episode (median of {len(cli)}):")
    print(f"  auvdive run                       {c:7.2f} s")
    print(f"  Python Env (built, stepped)       {p:7.2f} s  ratio {p / c:.2f} (goal <= 1.2)")
    print(f"  Python Env (reset + steps only)   {pl:7.2f} s  ratio {pl / c:.2f}")
    print(f"  auvdive.run, a callable, out=DIR  {pr:7.2f} s  ratio {pr / c:.2f}")


if __name__ == "__main__":
    main()
