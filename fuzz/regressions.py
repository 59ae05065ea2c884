#!/usr/bin/python3
# Writes the regression inputs of the seed corpus (fuzz/corpus/*/regress_*): every
# class of input that once broke the loader (issue 15), built from the tiny scene in
# tests/scenes/good_tiny.yaml. Run with Debian's python3 from the repository root;
# the output is committed, so this only needs rerunning when a class is added.
import os

base = open("tests/scenes/good_tiny.yaml").read()
scene = {
    "deep_parentheses": base.replace("max: 1}", "max: " + "(" * 3000 + "1" + ")" * 3000 + "}"),
    "long_expression": base.replace("max: 1}", "max: " + "+".join(["1"] * 2000) + "}"),
    "list_as_key": base + "? [a, b]\n: 1\n",
    "map_as_key": base.replace("invariant: {x: [0, 1]", "invariant: {{x: 1}: [0, 1]"),
    "nul_in_key": base.replace("name: tiny", "name: tiny\n\"na\\0me\": 1"),
    "huge_bound": base.replace("max: 1}", "max: 1e308}"),
    "huge_invariant": base.replace("x: [0, 1], y", "x: [-1e308, 1e308], y"),
    "repeated_key": base.replace("max: 1}", "max: 1, max: -5}"),
    "repeated_invariant": base.replace("task:", "invariant: {x: [1, 0], y: [0, 1]}\ntask:"),
    "repeated_transitions": base.replace("task:", "transitions: []\ntask:"),
    "hex_number": base.replace("max: 1}", "max: 0x10}"),
    "subnormal": base.replace("max: 1}", "max: 1e-308}"),
    "deep_yaml_flow": "name: " + "[" * 3000 + "]" * 3000 + "\n",
    "deep_yaml_block": "name:\n  " + "- " * 2100 + "x\n",
    "many_variables": base.replace("  - {name: y, unit: m}\n", "".join("  - {name: v%d}\n" % i for i in range(40))),
    "many_locations": base.replace("  - name: b\n", "".join("  - {name: l%d, flow: {x: u}}\n" % i for i in range(1100)) + "  - name: b\n"),
    "alias_bomb": "a: &a [x, x, x, x, x, x, x, x, x]\n" + "".join(
        "%s: &%s [%s]\n" % (chr(98 + i), chr(98 + i), ", ".join(["*" + chr(97 + i)] * 9)) for i in range(8)) + base,
    "no_transitions": base.replace(base[base.index("transitions:"):base.index("task:")], ""),
}
expression = {
    "deep_parentheses": "(" * 30000 + "1" + ")" * 30000,
    "deep_unary": "-" * 5000 + "1",
    "hex": "0x10",
    "subnormal": "1e-308",
    "overflow": "1e309",
    "huge_product": "1e308*10",
    "division_by_zero": "1/(m_a-m_a)",
    "long_sum": "+".join(["1.5"] * 1500),
}
run_files = {
    "trajectory_nan": "t,location,x1,x2,u1,u2\n0,z1,0,0,0,0\nnan,z1,inf,-inf,1e308,0\n",
    "trajectory_short_row": "t,location,x1,x2,u1,u2\n0,z1,0\n",
    "trajectory_unknown_location": "t,location,x1,x2,u1,u2\n0,nowhere,0,0,0,0\n",
    "summary_deep": "{\"scene\": " + "[" * 3000 + "]" * 3000 + "}",
    "summary_scene_number": "{\"scene\": 5}",
}
for target, inputs in (("fuzz_scene", scene), ("fuzz_expression", expression), ("fuzz_run_files", run_files)):
    os.makedirs("fuzz/corpus/" + target, exist_ok=True)
    for name, text in inputs.items():
        with open("fuzz/corpus/%s/regress_%s" % (target, name), "w") as out:
            out.write(text)
