"""What an ablation run trains and evaluates, where each stage writes, and the paper's numbers.

Layout of the run folder ``OUT``:

- ``ablations.json``: the plan (everything that changes results); a rerun must match it.
- ``episodes/``: the shared perturbed-expert collect (every variant and seed trains on it).
- ``expert/suite/``: the expert's evaluation of the suite.
- ``runs/<variant>-s<seed>/``: ``train/`` (the first training), ``episodes/`` (the shared episodes,
  linked, plus the run's own DAgger episodes), ``dagger<r>/`` (fine-tunes), ``suite/`` (its evaluation).
- ``report/`` and ``tables.md``: the report of every finished evaluation and the paper's tables.
"""

from __future__ import annotations

import dataclasses
import json
from dataclasses import dataclass, field
from pathlib import Path

from metdrive_sumo.atomic import write_text_atomic
from metdrive_sumo.data.collect import TRAINING_TOWNS
from metdrive_sumo.errors import UserError
from metdrive_sumo.training.recipe import TrainRecipe


@dataclass(frozen=True)
class PaperRow:
    table: str  # "I", "II" or "III"
    method: str  # as the paper names the row
    ds: float
    rc: float
    infraction_score: float


PAPER_ROWS = {  # the METDrive paper, CARLA Longest6
    "metdrive": PaperRow("I", "METDrive (ours in the paper)", 70, 94, 0.78),
    "transfuser": PaperRow("I", "TransFuser++", 69, 94, 0.72),
    "metdrive-no-tg": PaperRow("II", "w/o temporal guidance loss", 68, 89, 0.70),
    "metdrive-raw-angle": PaperRow("III", "(θ1, θ2)+(u1, u2)+(ψ1, ψ2)+δ", 66, 87, 0.69),
    "metdrive-raw-vector": PaperRow("III", "θ+u+ψ", 65, 83, 0.64),
}
DEFAULT_SEEDS = {"metdrive": 3, "transfuser": 3, "metdrive-no-tg": 2, "metdrive-raw-angle": 2,
                 "metdrive-raw-vector": 2}
PLAN_FILE = "ablations.json"


@dataclass(frozen=True)
class TrainingRun:
    """One variant trained from one seed."""

    variant: str
    seed: int
    folder: Path

    @property
    def label(self) -> str:
        return f"{self.variant}-s{self.seed}"

    @property
    def agent(self) -> str:
        """The agent that drives the checkpoint (the TransFuser baseline has no temporal branch)."""
        return "transfuser" if self.variant == "transfuser" else "metdrive"


@dataclass(frozen=True)
class AblationPlan:
    """Every variant with its number of training seeds, one expert collect, one training recipe."""

    out: Path
    scenario: Path
    seeds: dict[str, int] = field(default_factory=lambda: dict(DEFAULT_SEEDS))
    collect_nets: tuple[str, ...] = TRAINING_TOWNS
    collect_routes: int = 4  # per collect net
    route_length_m: float = 1000.0
    traffic: str = "dense"
    collect_seed: int = 0
    dagger_rounds: int = 1
    dagger_epochs: int = 1
    dagger_lr: float = 5e-4
    recipe: TrainRecipe = TrainRecipe()  # its variant and seed are set per run
    expert: bool = True  # evaluate the expert on the suite as well

    def __post_init__(self) -> None:
        unknown = sorted(set(self.seeds) - set(PAPER_ROWS))
        if unknown:
            raise UserError(f"unknown variant {unknown[0]!r} (variants: {', '.join(PAPER_ROWS)})")
        if not self.seeds or min(self.seeds.values()) < 1:
            raise UserError("every variant needs at least 1 training seed")
        if self.collect_routes < 1 or self.dagger_rounds < 0 or self.dagger_epochs < 1:
            raise UserError("need --routes >= 1, --dagger-rounds >= 0 and --dagger-epochs >= 1")
        if not self.scenario.is_file():
            raise UserError(f"no scenario file {self.scenario}")

    @property
    def episodes(self) -> Path:
        return self.out / "episodes"

    def runs(self) -> list[TrainingRun]:
        """Seed 0 of every variant first, then seed 1, ...: a stopped run has whole seeds of each cell."""
        return [TrainingRun(variant, seed, self.out / "runs" / f"{variant}-s{seed}")
                for seed in range(max(self.seeds.values())) for variant in self.seeds if seed < self.seeds[variant]]

    def recipe_of(self, run: TrainingRun) -> TrainRecipe:
        return self.recipe.replace(variant=run.variant, seed=run.seed)

    def to_json(self) -> dict[str, object]:
        plan = {f.name: getattr(self, f.name) for f in dataclasses.fields(self) if f.name not in ("out", "recipe")}
        plan["collect_nets"] = list(self.collect_nets)
        return {**plan, "scenario": str(self.scenario), "scenario_text": self.scenario.read_text(),
                "recipe": self.recipe.to_dict()}

    def check_folder(self) -> None:
        """Write the plan into a new run folder, or check that a rerun's plan is the one the folder holds."""
        path = self.out / PLAN_FILE
        wanted = json.loads(json.dumps(self.to_json()))
        if path.exists():
            held = json.loads(path.read_text())
            changed = sorted(key for key in set(held) | set(wanted) if held.get(key) != wanted.get(key))
            if changed:
                raise UserError(f"{self.out} holds an ablation run with other settings ({', '.join(changed)}): "
                                f"rerun with its settings to continue it, or choose another --out")
            return
        if self.out.exists() and any(self.out.iterdir()):
            raise UserError(f"{self.out} is not empty and holds no ablation run: choose another --out")
        write_text_atomic(path, json.dumps(wanted, indent=1) + "\n")
