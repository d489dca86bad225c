"""Model speed on this CPU: the shipped agent's forward on real closed-loop inputs, batch-1 forward
(lite, paper; 1 and 2 threads), lite training throughput, and the cost of a full training step
relative to a forward pass alone.

Each measurement runs in a fresh interpreter (thread pools are not re-sized mid-process) and
reports the best of several repeats, so other load on a shared machine inflates it least. The
first section drives the shipped METDrive-lite agent 5 s through town02 in dense traffic, keeps every
policy step's inputs and times the agent's frozen network on them, one thread, as the loop runs it;
with ``--backends`` also ONNX Runtime (the agent's ``--backend onnxruntime``, its export cached as
the agent caches it) and OpenVINO (``pip install openvino``) on the same inputs, with their largest
difference from torch's outputs. The real-input times are taken as bench/bench_loop.py takes its
isolated forward: the best pass's mean per call, in wall and in the thread's CPU seconds.

    python bench/bench_model.py [--train-batch 32] [--aux] [--path-points 10] [--backends] [--real-only]

``--aux`` gives the models the auxiliary heads of ``checkpoints/metdrive-lite-aux.pt`` (occupancy and
light, weight 1); ``--path-points`` the shipped model's path head (default 10; 0: none).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))
from metdrive_sumo.model import build_model  # noqa: E402
from metdrive_sumo.model.inference import FrozenDriver  # noqa: E402


AUX_WEIGHTS = {"occupancy_weight": 1.0, "light_weight": 1.0}


def synthetic_batch(model: torch.nn.Module, batch: int) -> dict[str, torch.Tensor]:
    c = model.config
    generator = torch.Generator().manual_seed(0)
    return {
        "image": torch.rand(batch, 3, *c.image_hw, generator=generator),
        "bev": torch.rand(batch, c.bev_channels, *c.bev_hw, generator=generator),
        "history": torch.rand(batch, c.history_len, 5, generator=generator),
        "target_point": torch.rand(batch, 2, generator=generator) * 20,
        "speed_mps": torch.rand(batch, generator=generator) * 8,
        "waypoints": torch.rand(batch, c.num_waypoints, 2, generator=generator) * 8,
        "occupancy": (torch.rand(batch, 1, c.bev_hw[0] // 4, c.bev_hw[1] // 4, generator=generator) > 0.9).float(),
        "light_hazard": (torch.rand(batch, generator=generator) > 0.7).float(),
        "path": torch.rand(batch, c.num_path_points, 2, generator=generator) * 10,
    }


def best_seconds(run, calls: int, repeats: int) -> float:
    run()
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(calls):
            run()
        best = min(best, (time.perf_counter() - start) / calls)
    return best


def measure(preset: str, threads: int, batch: int, train: bool, aux: bool, path_points: int) -> dict[str, float]:
    """Runs in the worker process: seconds per forward (and per training step when ``train``)."""
    torch.set_num_threads(threads)
    torch.manual_seed(0)
    model = build_model(preset, "metdrive", num_path_points=path_points, **(AUX_WEIGHTS if aux else {}))
    inputs = synthetic_batch(model, batch)
    calls, repeats = (20, 5) if preset == "lite" and batch == 1 else (2, 3)
    model.eval()
    with torch.inference_mode():
        result = {"forward_s": best_seconds(lambda: model(inputs, with_aux=aux), calls, repeats)}
    if batch == 1:
        driver = FrozenDriver(model, inputs)
        result["frozen_forward_s"] = best_seconds(lambda: driver(inputs), calls, repeats)
    if train:
        model.train()
        optimizer = torch.optim.AdamW(model.parameters(), lr=1e-4)

        def step() -> None:
            optimizer.zero_grad(set_to_none=True)
            model.loss(inputs)["loss"].backward()
            optimizer.step()

        result["train_step_s"] = best_seconds(step, 2, 3)
    return result


def recorded_inputs(seconds_s: float) -> tuple[object, list[dict[str, torch.Tensor]]]:
    """The shipped agent after driving ``seconds_s`` of town02 dense traffic, and each policy step's inputs."""
    from metdrive_sumo.agents.registry import AgentSpec, make_agent
    from metdrive_sumo.evaluation.runner import RouteJob, run_route

    class Stop(Exception):
        pass

    agent, inputs = make_agent(AgentSpec()), []
    act = agent.act

    def recording_act(snapshot):
        if snapshot.time_s > seconds_s:
            raise Stop
        control = act(snapshot)
        inputs.append(agent.last_inputs)
        return control

    agent.act = recording_act
    try:
        run_route(RouteJob(net="town02", seed=1, route_length_m=300.0, traffic="dense"), agent)
    except Stop:
        pass
    return agent, inputs


def measure_real(backends: bool) -> dict[str, float]:
    """Runs in the worker process: ms per forward of the shipped agent's network on its real inputs,
    timed as bench/bench_loop.py times its isolated forward (the best pass's mean, wall and CPU)."""
    from bench_loop import best_mean_s

    from metdrive_sumo.model.inference import OnnxDriver, use_driving_threads

    use_driving_threads()
    agent, inputs = recorded_inputs(5.0)
    driver = agent._drivers[0]
    runs = {"torch frozen (the agent's driver)": driver}
    reference = [driver(x) for x in inputs]
    result: dict[str, float] = {}
    if backends:
        runs["ONNX Runtime (--backend onnxruntime)"] = OnnxDriver(agent.model, agent.checkpoint)
        runs["OpenVINO"] = openvino_run(agent.model, driver, inputs)
        for name, run in list(runs.items())[1:]:
            result[f"{name} max |diff|"] = max(float((out - ref[key]).abs().max()) for x, ref in zip(inputs, reference)
                                               for key, out in run(x).items())
    best = {name: (float("inf"), float("inf")) for name in runs}
    for _ in range(5):  # interleaved, so a burst of other load hits all alike
        for name, run in runs.items():
            wall_s, cpu_s = best_mean_s([lambda x=x, run=run: run(x) for x in inputs], passes=1)
            best[name] = (min(best[name][0], wall_s), min(best[name][1], cpu_s))
    return {**result, **{f"{name} ms": wall_s * 1e3 for name, (wall_s, _) in best.items()},
            **{f"{name} CPU ms": cpu_s * 1e3 for name, (_, cpu_s) in best.items()}, "steps": len(inputs)}


def openvino_run(model, driver, inputs):
    """The network under OpenVINO (converted from its TorchScript trace; one thread), outputs as the driver's."""
    import warnings

    import openvino

    from metdrive_sumo.model.inference import _PositionalInputs

    wrapper = _PositionalInputs(model, driver.keys).eval()
    example = tuple(inputs[0][key] for key in driver.keys)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        compiled = openvino.Core().compile_model(
            openvino.convert_model(torch.jit.trace(wrapper, example, check_trace=False), example_input=example), "CPU",
            {"INFERENCE_NUM_THREADS": 1, "PERFORMANCE_HINT": "LATENCY", "INFERENCE_PRECISION_HINT": "f32"})
    request = compiled.create_infer_request()
    return lambda x: {key: torch.from_numpy(out) for key, out in
                      zip(driver.outputs, request.infer([x[key].numpy() for key in driver.keys]).values())}


def in_subprocess(preset: str, threads: int, batch: int, train: bool, aux: bool, path_points: int) -> dict[str, float]:
    command = [sys.executable, __file__, "--worker", preset, str(threads), str(batch), str(int(train)), str(int(aux)),
               str(path_points)]
    output = subprocess.run(command, check=True, capture_output=True, text=True).stdout
    return json.loads(output.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--train-batch", type=int, default=32)
    parser.add_argument("--aux", action="store_true", help="with the occupancy and light heads")
    parser.add_argument("--path-points", type=int, default=10, help="points of the path head (0: none)")
    parser.add_argument("--backends", action="store_true", help="also ONNX Runtime and OpenVINO on the real inputs")
    parser.add_argument("--real-only", action="store_true", help="only the real-input section")
    parser.add_argument("--worker", nargs=6, help=argparse.SUPPRESS)
    parser.add_argument("--real-worker", type=int, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.real_worker is not None:
        print(json.dumps(measure_real(bool(args.real_worker))))
        return
    if args.worker:
        preset, threads, batch, train, aux, path_points = args.worker
        print(json.dumps(measure(preset, int(threads), int(batch), bool(int(train)), bool(int(aux)), int(path_points))))
        return

    heads = (", occupancy + light heads" if args.aux else "") + (f", {args.path_points}-point path head"
                                                                 if args.path_points else "")
    print(f"torch {torch.__version__}; the shipped checkpoint on real inputs, then METDrive (variant metdrive{heads}) "
          "on synthetic inputs; best of repeats")
    command = [sys.executable, __file__, "--real-worker", str(int(args.backends))]
    real = json.loads(subprocess.run(command, check=True, capture_output=True, text=True).stdout.strip().splitlines()[-1])
    print(f"\nshipped METDrive-lite, batch 1, 1 thread, {real.pop('steps')} real closed-loop inputs (town02 dense, 5 s)")
    for name, value in real.items():
        torch_ms = real["torch frozen (the agent's driver) " + ("CPU ms" if name.endswith("CPU ms") else "ms")]
        ratio = f"  (x{torch_ms / value:.2f} of torch)" if name.endswith(" ms") else ""
        print(f"  {name:60s} {value:10.3g}{ratio}")
    if args.real_only:
        return
    print("\nbatch-1 forward: eager (eval, inference_mode) and the agent's frozen TorchScript driver")
    for preset in ("lite", "paper"):
        for threads in (1, 2):
            result = in_subprocess(preset, threads, 1, False, args.aux, args.path_points)
            eager_s, frozen_s = result["forward_s"], result["frozen_forward_s"]
            print(f"  {preset:5s} threads={threads}: eager {eager_s * 1e3:7.1f} ms = {1 / eager_s:6.1f}/s, "
                  f"frozen {frozen_s * 1e3:7.1f} ms = {1 / frozen_s:6.1f}/s  (x{eager_s / frozen_s:.2f})")
    print(f"\nlite training (batch {args.train_batch}, L1 + TG{' + auxiliary BCE' if args.aux else ''}, AdamW step)")
    for threads in (1, 2):
        result = in_subprocess("lite", threads, args.train_batch, True, args.aux, args.path_points)
        step_s, forward_s = result["train_step_s"], result["forward_s"]
        print(f"  threads={threads}: {args.train_batch / step_s:6.1f} samples/s  step {step_s * 1e3:6.0f} ms, "
              f"forward alone {forward_s * 1e3:5.0f} ms  -> step / forward = {step_s / forward_s:4.2f}")


if __name__ == "__main__":
    main()
