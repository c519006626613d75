"""The option structs are the CLI's, with its defaults and docstrings that state them."""
import re

import stride


def cli_default(help_text, option):
    m = re.search(re.escape(option) + r" [^=\s]+(?: in \[[^\]]+\])?=(\S+)", help_text)
    assert m, f"{option} not in --help"
    return m.group(1)


def test_corridor_defaults_are_the_clis(cli):
    h = cli("corridor", "--help").stdout
    o = stride.CorridorPipelineOptions()
    assert float(cli_default(h, "--min-overlap")) == o.corridor.min_overlap_radius
    assert int(cli_default(h, "--rrt-iterations")) == o.seed_path.iterations
    assert int(cli_default(h, "--seed")) == o.seed_path.seed
    assert cli_default(h, "--seed-path") == o.seed_path.method.name
    assert cli_default(h, "--method") == o.method.name


def test_plan_and_run_defaults_are_the_clis(cli):
    h = cli("plan", "--help").stdout
    assert int(cli_default(h, "--horizon")) == stride.SequentialMpcOptions().mpc.N
    assert cli_default(h, "--solver") == stride.SequentialMpcOptions().solver.name
    h = cli("run", "--help").stdout
    d = stride.DigitRunOptions()
    assert float(cli_default(h, "--safety-margin")) == d.mpc.pipeline.safety_margin
    # Digit's MPC is the paper's with digitCorridorMpcOptions' changes; the LIP's keeps the paper's.
    assert d.mpc.moving_margin == 0.2 and stride.SequentialMpcOptions().moving_margin == 0
    assert d.mpc.mpc.capture_lookahead == 4.2 and stride.SequentialMpcOptions().mpc.capture_lookahead == 1.4
    assert d.step_timing.enabled


def test_help_states_each_default_and_its_source():
    doc = stride.CorridorOptions.min_overlap_radius.__doc__
    assert "--min-overlap" in doc and "Default: 0.05" in doc and "planner/corridor/poly_fs_gen.h" in doc
    assert "Default: 3 (planner/mpc/mpc_params.h)" in stride.MpcParams.N.__doc__
    assert "min_overlap_radius=0.05" in repr(stride.CorridorOptions())


def test_options_are_independent_copies_and_nested_fields_write_through():
    a = stride.CorridorPipelineOptions()
    b = a.copy()
    a.corridor.min_overlap_radius = 0.2
    a.seed_path.seed = 7
    assert a.corridor.min_overlap_radius == 0.2 and a.seed_path.seed == 7
    assert b.corridor.min_overlap_radius == 0.05 and b.seed_path.seed == 1
