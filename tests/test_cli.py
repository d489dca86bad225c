"""`metdrive-sumo` as a user runs it: a real route, the results file, and one clear line for bad input."""

from __future__ import annotations

import json
from pathlib import Path

import pytest


def test_run_drives_a_route_and_writes_leaderboard_results(cli, tmp_path: Path) -> None:
    done = cli("run", "--net", "town02", "--seed", "1", "--route-length", "300", "--quiet", "--out", "out",
               cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "DS " in done.stdout and "RC " in done.stdout and "IS " in done.stdout
    results = json.loads((tmp_path / "out" / "simulation_results.json").read_text())
    checkpoint = results["_checkpoint"]
    assert checkpoint["progress"] == [1, 1]
    assert checkpoint["records"][0]["meta"]["route_length"] >= 300
    assert results["labels"][:3] == ["Avg. driving score", "Avg. route completion", "Avg. infraction penalty"]
    assert [p.name for p in (tmp_path / "out").iterdir()] == ["simulation_results.json"]


def test_nets_list_shows_every_town(cli, tmp_path: Path) -> None:
    done = cli("nets", "list", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    for town in ("town01", "town02", "town03", "town04", "town05", "town06", "town07", "town10"):
        assert town in done.stdout


@pytest.mark.parametrize("args, message", [
    (("--net", "town99"), "unknown town 'town99'"),
    (("--net", "missing.net.xml"), "not found"),
    (("--net", "{tmp}/bad.net.xml"), "bad.net.xml"),
    (("--net", "{tmp}/notes.txt"), "notes.txt"),
    (("--net", "town02", "--edges", "no_such_edge"), "no_such_edge"),
    (("--net", "town02", "--route-length", "-5"), "must be positive"),
    (("--net", "town02", "--traffic", "rush"), "invalid choice"),
    (("--net", "town02", "--route-length", "1000000"), "route"),
    (("--net", "town02", "--aim-index", "-1"), "aim_index must be >= 0"),
    (("--net", "town02", "--start-speed", "-1"), "--start-speed: must be >= 0"),
    (("--net", "town02", "--light-threshold", "1.5"), "--light-threshold: must be between 0 and 1"),
    (("--net", "town02", "--agent", "expert", "--start-speed", "1"), "no checkpoint, backend, start speed or light"),
    (("--net", "town02", "--agent", "expert", "--light-threshold", "0.5"), "no checkpoint, backend, start speed or light"),
])
def test_bad_input_gives_one_error_line_and_no_results(bad_input, tmp_path: Path, args: tuple[str, ...],
                                                       message: str) -> None:
    (tmp_path / "bad.net.xml").write_text("<net><edge id='a'")
    (tmp_path / "notes.txt").write_text("not a net")
    args = tuple(a.replace("{tmp}", str(tmp_path)) for a in args)
    bad_input("run", *args, "--quiet", "--out", "out", cwd=tmp_path, message=message)
    assert not (tmp_path / "out").exists()


def test_train_pipeline_and_the_python_api_share_one_recipe_by_default() -> None:
    import inspect

    from metdrive_sumo.cli import build_parser
    from metdrive_sumo.cli_options import train_recipe
    from metdrive_sumo.data.dataset import EpisodeDataset
    from metdrive_sumo.training.data import open_training_data
    from metdrive_sumo.training.recipe import TrainRecipe
    from metdrive_sumo.training.train import train_folder

    parser = build_parser()
    shipped = TrainRecipe()
    assert train_recipe(parser.parse_args(["train", "--data", "d", "--out", "o"])) == shipped
    assert train_recipe(parser.parse_args(["pipeline", "--out", "o"])) == shipped
    assert inspect.signature(train_folder).parameters["recipe"].default == shipped
    for api in (open_training_data, EpisodeDataset):
        defaults = {name: p.default for name, p in inspect.signature(api).parameters.items()}
        assert {name: defaults[name] for name in shipped.sample_options()} == shipped.sample_options(), api
    assert (shipped.path_points, shipped.viewpoint_shift, shipped.history_controls, shipped.target_rule) == \
           (10, 0.5, "controller", "junctions-7.5m")  # the shipped chain's (results/lite-checkpoints)
    changed = train_recipe(parser.parse_args(["train", "--data", "d", "--out", "o", "--path-points", "0",
                                              "--model", "transfuser", "--init", "a.pt", "--seed", "3"]))
    assert changed == shipped.replace(path_points=0, variant="transfuser", init_from="a.pt", seed=3)


def test_every_option_states_its_default_and_meaning(cli, tmp_path: Path) -> None:
    import argparse

    from metdrive_sumo.cli import build_parser

    def parsers(parser: argparse.ArgumentParser):
        yield parser
        for action in parser._actions:
            if isinstance(action, argparse._SubParsersAction):
                for child in action.choices.values():
                    yield from parsers(child)

    undocumented = []
    for parser in parsers(build_parser()):
        for action in parser._actions:
            if action.option_strings and not action.required and action.default != argparse.SUPPRESS:
                shown = parser.formatter_class(parser.prog)._get_help_string(action)
                if not action.help or "default" not in shown:
                    undocumented.append(f"{parser.prog} {action.option_strings[0]}")
    assert not undocumented
    run_help = " ".join(cli("run", "--help", cwd=tmp_path).stdout.split())
    for shown in ("--seed SEED seed of the route, the traffic and the agent (default: 0)",
                  "--route-length M length of each random route in metres: a route is L to 1.6 L long and "
                  "drives no edge twice; on a net without one, the error names the lengths its routes have "
                  "(default: 1000.0)",
                  "(world.traffic) (default: dense)"):
        assert shown in run_help


def test_version_prints_the_package_version(cli, tmp_path: Path) -> None:
    from importlib.metadata import version

    done = cli("--version", cwd=tmp_path)
    assert done.returncode == 0 and done.stdout.strip() == f"metdrive-sumo {version('metdrive-sumo')}"


@pytest.mark.parametrize("args, message", [
    (("train", "--data", ".", "--out", "o", "--path-points", "1"), "num_path_points"),  # a config value
    (("eval", "--nets", "town02", "--workers", "0"), "--workers: must be >= 1"),
])  # an OS error on a path the user named: test_recording.test_bad_paths_give_one_error_line
def test_other_commands_report_bad_input_in_one_line(bad_input, tmp_path: Path, args: tuple[str, ...],
                                                     message: str) -> None:
    bad_input(*args, cwd=tmp_path, message=message)
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize("internal", [ValueError("an array of the wrong shape"),
                                      OSError(2, "No such file or directory", "/nowhere/the/user/named")])
def test_an_internal_error_is_not_reported_as_the_users_mistake(monkeypatch, capsys, internal: Exception) -> None:
    from metdrive_sumo import cli as command_line
    from metdrive_sumo.world import towns

    def broken(name: str) -> None:
        raise internal

    monkeypatch.setattr(towns, "town_info", broken)
    with pytest.raises(type(internal)):
        command_line.main(["nets", "list"])
    assert "error:" not in capsys.readouterr().err
