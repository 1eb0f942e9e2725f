"""The study plan (docs/formats/study.md) of a validation script's one-factor sweep, run through
`hmadem study`: one specimen a case, every case on the same packings (`seeds = "replicate"`),
each taken at its end. Each case is a level of one factor with its `--set` overrides and,
optionally, its own base scenario; a `packing` factor (key `scenario.seed`) gives cases their
own seed where they need one."""


def _quoted(texts):
    return ", ".join(f'"{t}"' for t in texts)


def sweep_plan(base, common, cases, factor, packing=None):
    """The plan's text. `base`: the base scenario (absolute path); `common`: the --set overrides
    of every case; `cases`: {name: (overrides, base scenario or None)}, one [[run]] row each, in
    order; `factor`: the factor's name; `packing`: {name: seed} for every case, or None."""
    lines = ["[study]", f'base = "{base}"', "replicates = 1", "seed = 1", 'seeds = "replicate"',
             'take = "end"', f"set = [{_quoted(common)}]", "", f"[factors.{factor}]"]
    for code, (name, (sets, own_base)) in enumerate(cases.items()):
        other = f', base = "{own_base}"' if own_base else ""
        lines.append(f'levels."{name}" = {{ code = {code}, set = [{_quoted(sets)}]{other} }}')
    if packing:
        lines += ["", "[factors.packing]", 'key = "scenario.seed"']
    lines.append("")
    for name in cases:
        lines += ["[[run]]", f'id = "{name}"', f'{factor} = "{name}"']
        lines += [f"packing = {packing[name]}"] if packing else []
        lines.append("")
    return "\n".join(lines)
