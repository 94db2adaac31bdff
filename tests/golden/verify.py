#!/usr/bin/env python3
"""verify.py - check the expected outputs tests/golden/*.out independently.

`make check` runs it through tests/verify.sh whenever python3 is
installed (and shows a skip when it is not); by hand,

    python3 tests/golden/verify.py        (from the source tree)

It reads every .out file, cuts it into blocks (a pose report, a statics
report, a sweep table, a CSV export, a grid summary, a point listing), and
checks every number of every block against model.py's independent solve of
the design the case's .hp script has at that point (listed per case below).
A printed number must equal the model's value rounded to the printed
decimals (within half a unit of the last digit); CSV numbers, printed at
full precision, within 1e-6.  A pose the program reports as not solved
must be one the model cannot assemble either.  Prints one line per block
and exits 1 on any mismatch.
"""
import math
import os
import re
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import model as M  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PRESETS = os.path.join(HERE, "..", "..", "presets")
failures = 0
checked = 0


def preset(name):
    return M.Design.preset(os.path.join(PRESETS, name + ".hp"))


def fail(msg):
    global failures
    failures += 1
    print("FAIL: " + msg)


def close(printed, value, what, csv=False, scale=0.0):
    """printed: the text the program wrote; value: the model's.  scale: the
    lever (mm) of a velocity-derived value: the model's finite-difference
    velocities (model.py) put those off by up to about 2e-8 of it."""
    global checked
    checked += 1
    x = float(printed)
    if csv:
        tol = 1e-6 + 1e-7 * scale
    else:
        dec = len(printed.split(".")[1]) if "." in printed else 0
        tol = 0.5 * 10 ** -dec + 1e-9 + 1e-7 * scale
    if not abs(x - value) <= tol:
        fail("%s: printed %s, model %.9f" % (what, printed, value))


_models = {}


def model_of(d):
    key = repr(sorted(d.__dict__.items(), key=lambda kv: kv[0]))
    if key not in _models:
        _models[key] = M.Model(d)
    return _models[key]


def expect_unsolvable(d, travel, rack, what):
    try:
        model_of(d).solve(travel, rack)
    except (ArithmeticError, ZeroDivisionError, ValueError):
        return
    fail("%s: the program did not solve it, the model did" % what)


# --- block parsers -------------------------------------------------------

POSE = re.compile(r"pose at travel (\S+) mm, rack (\S+) mm: (.*)")
TABLE_COLS = ["travel", "rack", "camber", "toe", "steer", "track", "caster",
              "kpi", "scrub", "trail", "strut"]


def parse_pose(lines, i):
    """The pose report starting at lines[i]: its data and the next index."""
    m = POSE.match(lines[i])
    vals, i = {}, i + 1
    while i < len(lines) and re.match(r"  [a-z_]+ +-?\d", lines[i]):
        w = lines[i].split()
        vals[w[0]] = w[1]
        i += 1
    pts = {}
    if i < len(lines) and lines[i].startswith("moved points"):
        for j in range(6):
            w = lines[i + 1 + j].split()
            pts[w[0]] = w[1:4]
        i += 7
    return (m.group(1), m.group(2), m.group(3), vals, pts), i


def blocks(lines):
    """Yield (kind, data) for every checkable block of an output."""
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("statics at design"):
            pose, i = parse_pose(lines, i + 1)
            if not lines[i].startswith("mechanism:"):
                fail("no mechanism block after the statics pose")
            yield "statics", (pose, lines[i:i + 8])
            i += 8
            continue
        if POSE.match(line):
            pose, i = parse_pose(lines, i)
            yield "pose", pose
            continue
        if line.split()[:3] == ["travel", "rack", "camber"]:
            rows, i = [], i + 2
            while i < len(lines) and re.match(r" *-?\d", lines[i]) and "could not" not in lines[i]:
                rows.append(lines[i].split())
                i += 1
            note = None
            if i < len(lines) and "could not be solved" in lines[i]:
                note = lines[i]
                i += 1
            yield "table", (rows, note)
            continue
        if line.startswith("travel_mm,"):
            head, rows, i = line.split(","), [], i + 1
            while i < len(lines) and re.match(r"-?\d", lines[i]) and "," in lines[i]:
                rows.append(lines[i].split(","))
                i += 1
            yield "csv", (head, rows)
            continue
        if line.startswith("grid sweep:"):
            yield "grid", line
        i += 1


# --- block checks ----------------------------------------------------------

def check_pose(d, data, where):
    t, r, status, vals, pts = data
    travel, rack = float(t), float(r)
    if status != "ok":
        expect_unsolvable(d, travel, rack, where)
        if vals or pts:
            fail(where + ": a failed pose printed values")
        return
    v = model_of(d).charac(travel, rack)
    v.update(model_of(d).vehicle(travel, rack))
    for name, printed in vals.items():
        if name == "strut_ratio":
            close(printed, model_of(d).strut_ratio(travel, rack), where + " strut_ratio")
        elif v.get(name) is None:
            fail("%s %s: printed %s, not defined by the model" % (where, name, printed))
        else:
            close(printed, v[name], where + " " + name, scale=lever(v, name))
    for name in VEHICLE:
        if (name in vals) != (v[name] is not None):
            fail("%s %s: %s" % (where, name, "missing" if name not in vals else "not defined"))
    for name, xyz in pts.items():
        for k in range(3):
            close(xyz[k], v["points"][name][k], "%s point %s[%d]" % (where, name, k))
    if d.kind == "macpherson" and "strut" not in vals:
        fail(where + ": no strut row for a MacPherson")


def check_mechanism(d, mech, where):
    p, m = d.pt, model_of(d)
    if not mech[1].strip().startswith("DOF (Grubler, eq. 3-2)  2 = 6*5 - (5*3 + 4*1 + 3*3)"):
        fail(where + ": DOF line " + mech[1])
    close(M.NUM.findall(mech[2])[-1], M.dist(p["B"], p["B0"]), where + " tie rod")
    ad = re.findall(r"[-\d.]+", mech[3].split("A-E")[1])
    close(ad[0], M.dist(p["A"], p["D"]), where + " |A-D|")
    close(ad[1], M.dist(p["A"], p["E"]), where + " |A-E|")
    ax = re.findall(r"-?\d+\.\d+", mech[4])
    q = p["C0"] if d.kind == "macpherson" else p["C"]
    for k in range(3):
        close(ax[k], p["A"][k], where + " axis A")
        close(ax[3 + k], q[k], where + " axis top")
    cp = re.findall(r"-?\d+\.\d+", mech[5])
    for k in range(3):
        close(cp[k], m.T0[k], where + " contact patch")
    close(re.findall(r"-?\d+\.\d+", mech[6])[0], m.arm_rate(), where + " patch rise per arm turn")
    veh = re.findall(r"-?\d+\.\d+", mech[7])
    close(veh[0], d.track_value(), where + " track")
    for k, name in enumerate(["wheelbase", "turn-radius", "rear-cg"]):
        close(veh[1 + k], float(d.settings[name]), where + " " + name)


def check_table(d, data, where):
    rows, note = data
    nfail = 0
    for row in rows:
        travel, rack, status = float(row[0]), float(row[1]), row[-1]
        w = "%s row %s %s" % (where, row[0], row[1])
        if status != "ok":
            nfail += 1
            if any(x != "-" for x in row[2:-1]):
                fail(w + ": a failed row printed values")
            expect_unsolvable(d, travel, rack, w)
            continue
        v = model_of(d).charac(travel, rack)
        for k, name in enumerate(TABLE_COLS[2:], start=2):
            if name == "strut" and d.kind != "macpherson":
                if row[k] != "-":
                    fail(w + ": strut value for a wishbone")
                continue
            close(row[k], v[name], w + " " + name)
    if nfail:
        if not note or M.nums(note)[:2] != [nfail, len(rows)]:
            fail(where + ": failure count line " + str(note))
    elif note:
        fail(where + ": a failure count line with no failures")


CSV_HEAD = ["travel_mm", "rack_mm", "camber_deg", "toe_deg", "steer_deg", "track_mm",
            "caster_deg", "kpi_deg", "scrub_mm", "trail_mm", "hub_trail_mm",
            "kp_offset_mm", "normal_trail_mm", "wc_x_mm", "wc_y_mm",
            "wc_z_mm", "strut_mm", "strut_ratio", "wheelbase_mm", "arm_deg",
            "fvic_y_mm", "fvic_z_mm", "fvsa_mm", "svic_x_mm", "svic_z_mm", "svsa_mm",
            "rc_height_mm", "rc_lateral_mm", "anti_dive_pct", "anti_lift_pct",
            "arm_fvic_y_mm", "arm_fvic_z_mm", "arm_rc_height_mm",
            "arb_dz_mm", "arb_dz_ratio", "arb_twist_eq_deg", "arb_twist_deg",
            "arb_dtwist_deg_per_mm", "arb_link_deg", "spring_mm", "spring_ratio",
            "wheel_rate_n_per_mm", "status"]
# the accessories' columns: the golden designs have no anti-roll bar or
# spring points, so these must be empty (tests/test-arb.c checks values)
ACCESSORY = ("arb_", "spring_", "wheel_rate_")
# the velocity-derived characteristics (model.py's vehicle), and the lever
# that scales the model's error in each: the swing-arm lengths
VEHICLE = ["fvic_y", "fvic_z", "fvsa", "svic_x", "svic_z", "svsa", "rc_height",
           "rc_lateral", "anti_dive", "anti_lift", "arm_fvic_y", "arm_fvic_z", "arm_rc"]
LEVER = {"svic_x": "svsa", "svic_z": "svsa", "svsa": "svsa", "anti_dive": "svsa",
         "anti_lift": "svsa"}


def lever(v, key):
    if key not in VEHICLE and key != "arm_rc_height":
        return 0.0
    return v[LEVER.get(key, "fvsa")]


def check_csv(d, data, where):
    head, rows = data
    if head != CSV_HEAD:
        fail(where + ": CSV header " + ",".join(head))
    for row in rows:
        w = "%s csv %s %s" % (where, row[0], row[1])
        if len(row) != len(head):
            fail(w + ": %d fields" % len(row))
            continue
        travel, rack, status = float(row[0]), float(row[1]), row[-1]
        if status != "ok":
            if any(row[2:-1]):
                fail(w + ": a failed row has values")
            expect_unsolvable(d, travel, rack, w)
            continue
        v = model_of(d).charac(travel, rack)
        v.update(model_of(d).vehicle(travel, rack))
        for name, text in zip(head[2:-1], row[2:-1]):
            if name.startswith(ACCESSORY):
                if text:
                    fail(w + " " + name + ": a value without the accessory's points")
                continue
            key = name.rsplit("_", 1)[0] if name != "strut_ratio" else name
            if d.kind != "macpherson" and key in ("strut", "strut_ratio"):
                if text:
                    fail(w + ": strut value for a wishbone")
                continue
            value = model_of(d).strut_ratio(travel, rack) if key == "strut_ratio" else v[key]
            if value is None:
                if text:
                    fail(w + " " + name + ": a value the model does not define")
                continue
            close(text, value, w + " " + name, csv=True, scale=lever(v, key))


def check_grid(line, spec, where):
    """spec: (travel range, rack range) the sweep used."""
    (t0, t1, ts), (r0, r1, rs) = spec
    nt = int(math.floor(abs(t1 - t0) / ts + 1e-9)) + 1
    nr = int(math.floor(abs(r1 - r0) / rs + 1e-9)) + 1
    want = "grid sweep: %d poses (%d travel x %d rack), 0 not solved" % (nt * nr, nt, nr)
    if not line.startswith(want):
        fail("%s: %r, expected %r" % (where, line, want))


def check_all_grid_poses(d, spec, where):
    (t0, t1, ts), (r0, r1, rs) = spec
    nt = int(math.floor(abs(t1 - t0) / ts + 1e-9)) + 1
    nr = int(math.floor(abs(r1 - r0) / rs + 1e-9)) + 1
    for j in range(nr):
        for i in range(nt):
            travel, rack = t0 + i * ts, r0 + j * rs
            try:
                model_of(d).solve(travel, rack)
            except ArithmeticError:
                fail("%s: the model cannot solve %g %g of the grid" % (where, travel, rack))


# --- the cases: which design each block was printed from -------------------

def peugeot(): return preset("peugeot405")
def suv(): return preset("suv")


def with_(d, **kw):
    d = d.copy()
    for k, v in kw.items():
        d.set(k.replace("_", "-"), v)
    return d


def with_point(d, name, xyz):
    d = d.copy()
    d.pt[name] = list(xyz)
    return d


def settings_designs():
    base = with_(peugeot(), radius="310")
    cam = with_(base, static_camber="-1.5", static_toe="0.25")
    fwd = with_(base, forward="+x")
    left = with_(base, side="left")
    ctr = with_(base, track="auto", centre="10")
    return [cam, fwd, left, ctr]


CASES = {
    "statics-peugeot": lambda: [peugeot()] * 2,
    "statics-suv": lambda: [suv()],
    "statics-presets": lambda: [preset(n) for n in ("family-optimized", "sports", "suv-optimized")],
    "sweep-travel": lambda: [peugeot()] * 3 + [suv()] * 2,
    "sweep-rack": lambda: [peugeot()] * 2 + [suv()],
    "sweep-grid": lambda: [peugeot()] * 5,
    "export-csv": lambda: [peugeot()] * 2 + [suv()] * 4,
    "solve": lambda: [peugeot()] * 3 + [suv()],
    "solve-fail": lambda: [peugeot()] * 6,
    "settings": settings_designs,
}

GRIDS = {
    "sweep-grid": [((-80, 80, 10), (-60, 60, 10)), ((-10, 10, 10), (-5, 5, 5)),
                   ((-20, 20, 20), (0, 10, 10))],
    "export-csv": [((0, 10, 10), (0, 5, 5))],
}


def check_case(name):
    lines = open(os.path.join(HERE, name + ".out")).read().split("\n")
    designs = CASES[name]()
    grids = list(GRIDS.get(name, []))
    found = list(blocks(lines))
    if len(found) != len(designs):
        fail("%s: %d blocks, %d designs listed" % (name, len(found), len(designs)))
        return
    for k, ((kind, data), d) in enumerate(zip(found, designs)):
        where = "%s block %d (%s)" % (name, k + 1, kind)
        if kind == "grid":
            spec = grids.pop(0)
            check_grid(data, spec, where)
            check_all_grid_poses(d, spec, where)
        elif kind == "statics":
            check_pose(d, data[0], where)
            check_mechanism(d, data[1], where)
        else:
            {"pose": check_pose, "table": check_table, "csv": check_csv}[kind](d, data, where)
        print("checked " + where)


def check_points():
    """points.out: the listed coordinates are those of the preset files."""
    text = open(os.path.join(HERE, "points.out")).read()
    for pname, d in (("peugeot405", peugeot()), ("suv", suv())):
        for n, xyz in d.pt.items():
            pat = r"\n\s*%s\s+%s\s+%s\s+%s\s" % ((re.escape(n),) + tuple(
                re.escape("%.3f" % c) for c in xyz))
            if not re.search(pat, "\n" + text):
                fail("points.out: %s point %s %s not listed" % (pname, n, xyz))
    print("checked points.out against the preset files")


def check_params():
    text = open(os.path.join(HERE, "params.out")).read().split("\n")
    half = [l for l in text if l.startswith("  radius")]
    if len(half) != 2:
        fail("params.out: expected two tables")
        return
    i2 = text.index(half[1])
    for d, part in ((peugeot(), text[:i2]), (suv(), text[i2:])):
        got = {l.split()[0]: l[17:34].strip() for l in part if l.strip()}
        for name, value in d.settings.items():
            if got.get(name) != value:
                fail("params.out: %s is %r, the preset sets %r" % (name, got.get(name), value))
        for name, value in (("travel", "-80 80 10"), ("rack", "-60 60 10"),
                            ("static-camber", "0"), ("static-toe", "0")):
            if got.get(name) != value:
                fail("params.out: default %s is %r" % (name, got.get(name)))
    print("checked params.out against the preset files")


def main():
    for name in CASES:
        check_case(name)
    check_points()
    check_params()
    print("%d numbers checked, %d failures" % (checked, failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
