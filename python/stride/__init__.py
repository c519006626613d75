"""stride: safe-corridor planning and sequential MPC for bipedal robots (Narkhede et al., RA-L 2022).

The same library as the `stride` CLI, from Python (docs/python.md):

    import stride
    scene = stride.load_scene("scenes/fig7.json")
    corridor = stride.build_corridor(scene)              # seed path + Algorithm 1
    plan = stride.plan(scene, corridor)                  # sequential LIP MPC
    run = stride.run_digit(scene, corridor)              # Digit in MuJoCo
    stride.render_png(scene, "fig7.png", corridor=corridor)

Options are the CLI's structs with its defaults (help(stride.CorridorPipelineOptions)); bad input raises
stride.InputError (a ValueError) with the CLI's message; long work runs without the GIL, takes a
progress(label, done, total) callback and ends on Ctrl-C with KeyboardInterrupt.
"""
from ._stride import *  # noqa: F401,F403
