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
LOADS_FULL = re.compile(r"loads under (\S+) at travel (\S+) mm, rack (\S+) mm")
LOADS_TABLE = re.compile(r"loads at travel (\S+) mm, rack (\S+) mm")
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
        m = LOADS_FULL.match(line)
        if m:
            j = i + 1
            while j < len(lines) and not lines[j].startswith("loads "):
                j += 1
            yield "loads", (m.group(1), float(m.group(2)), float(m.group(3)), lines[i:j])
            i = j
            continue
        m = LOADS_TABLE.match(line)
        if m:
            j, blks = i + 2, []
            while j < len(lines) and lines[j].startswith("   ") and not lines[j].startswith("loads"):
                names, rows, j = lines[j].split(), [], j + 1
                while j < len(lines) and lines[j].startswith("  ") and not lines[j].startswith("   "):
                    parts = re.split(r"\s{2,}", lines[j].strip())
                    rows.append((parts[0], parts[1:]))
                    j += 1
                blks.append((names, rows))
            yield "loads-table", (float(m.group(1)), float(m.group(2)), blks)
            i = j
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
           "rc_lateral", "anti_dive", "anti_lift", "arm_fvic_y", "arm_fvic_z", "arm_rc_height"]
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


# --- the static loads: the upright's equilibrium, solved here --------------

G = 9.80665
VEHICLE_DEFAULTS = {"mass": 1400.0, "rear-cg": 1250.0, "wheelbase": 2500.0, "cg-height": 550.0,
                    "brake-front": 0.7, "load-bump": 3.0, "load-brake": 1.0, "load-drive": 0.5,
                    "load-corner": 1.0, "load-combined": 0.7, "load-impact-x": 2.0,
                    "load-impact-z": 3.0}


def vset(d, name):
    return float(d.settings.get(name, VEHICLE_DEFAULTS.get(name, 0.0)))


def standard_case(d, name):
    """(this wheel, other wheel): (fx, fy, fz, mz, at) by help case's formulas."""
    m, L, h = vset(d, "mass"), vset(d, "wheelbase"), vset(d, "cg-height")
    w0 = 0.5 * m * G * vset(d, "rear-cg") / L
    mf = m * vset(d, "rear-cg") / L
    inward = -1 if d.side == "left" else 1            # ISO y of this wheel's inward
    driven = d.settings.get("front-driven", "on") == "on"

    def rest(fz): return [0.0, 0.0, max(fz, 0.0), 0.0, "contact"]

    def braked(a):
        w = rest(w0 + 0.5 * m * G * a * h / L)
        w[0] = -0.5 * vset(d, "brake-front") * m * G * a
        return w

    def turn(a, outer, brake):
        mod, oth = (braked(a), braked(a)) if brake else (rest(w0), rest(w0))
        dw = mf * G * a * h / d.track_value()
        sign, way = (1, inward) if outer else (-1, -inward)
        mod[2] = max(mod[2] + sign * dw, 0.0)
        oth[2] = max(oth[2] - sign * dw, 0.0)
        mod[1], oth[1] = way * a * mod[2], way * a * oth[2]
        return mod, oth

    if name == "static": return rest(w0), rest(w0)
    if name == "bump": return rest(vset(d, "load-bump") * w0), rest(vset(d, "load-bump") * w0)
    if name == "braking": return braked(vset(d, "load-brake")), braked(vset(d, "load-brake"))
    if name == "drive":
        a = vset(d, "load-drive")
        w = rest(w0 - 0.5 * m * G * a * h / L)
        w[0] = 0.5 * m * G * a if driven else 0.0
        return w, list(w)
    if name == "corner-outer": return turn(vset(d, "load-corner"), True, False)
    if name == "corner-inner": return turn(vset(d, "load-corner"), False, False)
    if name == "brake-turn-outer": return turn(vset(d, "load-combined"), True, True)
    if name == "brake-turn-inner": return turn(vset(d, "load-combined"), False, True)
    if name == "pothole":
        return ([-vset(d, "load-impact-x") * w0, 0.0, vset(d, "load-impact-z") * w0, 0.0, "wheel-centre"],
                rest(w0))
    raise KeyError(name)


def rotate_about(axis, angle, v):
    return M.apply(M.rodrigues(M.scale(axis, angle)), v)


def statics(d, travel, rack, load, mirror=False):
    """This wheel's (or, mirror: the other's, as its mirror image at the
    opposite rack) members and joints under load (fx, fy, fz, mz, at)."""
    if mirror:
        rack = -rack
        load = [load[0], -load[1], load[2], -load[3], load[4]]
    m, p = model_of(d), d.pt
    q = m.place(m.solve(travel, rack))
    A, B, C, P, s = q["A"], q["B"], q["C"], q["P"], q["spin"]
    T, B0, fwd = m.patch(P, s), M.add(p["B0"], [0, rack, 0]), d.fwd_v()
    head = M.unit(M.cross([0, 0, 1], s))
    if M.dot(head, fwd) < 0:
        head = M.scale(head, -1)
    left = M.cross([0, 0, 1], head)
    F = M.add(M.add(M.scale(head, load[0]), M.scale(left, load[1])), [0, 0, load[2]])
    X = P if load[4] == "wheel-centre" else T
    Mc = [0, 0, 1000.0 * load[3]]
    sig = s if M.dot(M.cross(s, M.sub(P, T)), fwd) > 0 else M.scale(s, -1)
    msig = M.dot(sig, M.add(M.cross(M.sub(X, P), F), Mc))
    inboard = d.settings.get("brakes") == "inboard"
    driven = d.settings.get("front-driven", "on") == "on"
    if (msig > 0 and inboard) or (msig < 0 and (driven or inboard)):
        Mc = M.sub(Mc, M.scale(sig, msig))
    uDE = M.unit(M.sub(p["E"], p["D"]))
    nA = M.cross(uDE, M.sub(A, p["D"]))
    cols = [("A-D", M.unit(M.sub(p["D"], A)), A), ("A-E", M.unit(M.sub(p["E"], A)), A),
            ("tie-rod", M.unit(M.sub(B0, B)), B)]
    if d.kind == "macpherson":
        u = M.apply(q["R"], m.u0)
        e1 = M.unit(M.cross(u, [1, 0, 0]))
        cols += [("rod1", e1, p["C0"]), ("rod2", M.cross(u, e1), p["C0"])]
    else:
        foot = M.add(p["C0"], M.scale(uDE, M.dot(M.sub(C, p["C0"]), uDE)))
        cols += [("up1", uDE, C), ("up2", M.unit(M.sub(C, foot)), C)]
    S = None
    if "S" in p:  # on the lower arm: its turn about D-E carries S
        ang = math.radians(m.charac(travel, rack)["arm"])
        S = M.add(p["D"], rotate_about(uDE, ang, M.sub(p["S"], p["D"])))
        g = M.unit(M.sub(p["S0"], S))
        ms = M.dot(M.cross(M.sub(S, p["D"]), g), uDE)
        cols.append(("spring", M.scale(nA, ms / M.dot(nA, nA)), A))
    else:
        cols.append(("spring", u, C))
    rows = [[c[1][i] for c in cols] for i in range(3)]
    rows += [[M.cross(M.sub(c[2], A), c[1])[i] for c in cols] for i in range(3)]
    mom = M.add(M.cross(M.sub(X, A), F), Mc)
    x = M.solve_linear(rows, [-F[0], -F[1], -F[2], -mom[0], -mom[1], -mom[2]])
    f = {c[0]: x[k] for k, c in enumerate(cols)}
    out = {"A-D": f["A-D"], "A-E": f["A-E"], "tie-rod": f["tie-rod"], "spring": f["spring"]}
    onA = M.add(M.add(M.scale(cols[0][1], f["A-D"]), M.scale(cols[1][1], f["A-E"])),
                M.scale(cols[-1][1], f["spring"]) if S else [0, 0, 0])
    J = {"A": M.scale(onA, -1), "B": M.scale(cols[2][1], -f["tie-rod"])}
    J["B0"] = J["B"]
    J["D"], J["E"] = [0, 0, 0], [0, 0, 0]
    arm_loads = [(A, J["A"])]
    if S:
        arm_loads.append((S, M.scale(M.unit(M.sub(p["S0"], S)), f["spring"])))
        J["S0"] = M.scale(M.unit(M.sub(S, p["S0"])), f["spring"])
    for pt, g in arm_loads:                # legs in the plane, the rest as a beam
        e1, e2 = M.unit(M.sub(pt, p["D"])), M.unit(M.sub(pt, p["E"]))
        nn = M.cross(e1, e2)
        c12 = M.dot(e1, e2)
        l1 = (M.dot(g, e1) - c12 * M.dot(g, e2)) / M.dot(nn, nn)
        l2 = (M.dot(g, e2) - c12 * M.dot(g, e1)) / M.dot(nn, nn)
        across = M.scale(nn, M.dot(g, nn) / M.dot(nn, nn))
        t = M.dot(M.sub(pt, p["D"]), uDE) / M.dist(p["E"], p["D"])
        J["D"] = M.add(J["D"], M.add(M.scale(e1, l1), M.scale(across, 1 - t)))
        J["E"] = M.add(J["E"], M.add(M.scale(e2, l2), M.scale(across, t)))
    if d.kind == "macpherson":
        rod = M.add(M.scale(cols[3][1], f["rod1"]), M.scale(cols[4][1], f["rod2"]))
        J["C0"] = M.sub(M.scale(rod, -1), M.scale(u, f["spring"]))
        out["side"] = M.norm(rod)
        out["bending"] = M.norm(rod) * M.dot(M.sub(p["C0"], C), u) / 1000.0
    else:
        J["C"] = M.scale(M.add(M.scale(cols[3][1], f["up1"]), M.scale(cols[4][1], f["up2"])), -1)
        J["upper-axis"] = J["C"]
    out["joints"] = J
    out["rack"] = J["B0"][1] * (-1 if mirror else 1)
    return out


def jack_of(d, travel, rack, mirror=False):
    """Vertical force on the body through the links per N of the tyre's
    lateral force (the real wheel's, for mirror)."""
    z = statics(d, travel, rack, [0, 0, 1, 0, "contact"], mirror)["spring"]
    y = statics(d, travel, rack, [0, 1, 0, 0, "contact"], mirror)["spring"]
    return -y / z


def check_loads_full(d, data, where):
    name, travel, rack, lines = data
    mod, oth = USER.get(name) or standard_case(d, name)
    for row, want in (("this wheel", mod), ("other wheel", oth)):
        got = [l for l in lines if l.startswith("  " + row)]
        if not got:
            fail(where + ": no '%s' row" % row)
            continue
        for k, text in enumerate(got[0].split()[2:6]):
            close(text, want[k], "%s %s load %d" % (where, row, k))
    a = statics(d, travel, rack, mod)
    o = statics(d, travel, rack, oth, mirror=True)
    section = None
    seen = set()
    for l in lines:
        if l.startswith("members:") or l.startswith("joints:"):
            section = l.split(":")[0]
            continue
        w = l.split()
        if section == "members" and w and w[0] in a and l.startswith("  "):
            close(w[1], a[w[0]], "%s member %s" % (where, w[0]))
            seen.add(w[0])
        elif section == "joints" and len(w) >= 5 and w[0] in a["joints"]:
            for k in range(3):
                close(w[1 + k], a["joints"][w[0]][k], "%s joint %s[%d]" % (where, w[0], k))
            close(w[4], M.norm(a["joints"][w[0]]), "%s joint |%s|" % (where, w[0]))
            seen.add(w[0])
        elif l.startswith("strut: side load"):
            n = M.NUM.findall(l)
            close(n[0], a["side"], where + " side load")
            close(n[1], a["bending"], where + " bending")
        elif l.startswith("steering: rack force"):
            close(M.NUM.findall(l)[0], a["rack"] + o["rack"], where + " rack force")
        elif l.startswith("jacking: this wheel"):
            n = M.NUM.findall(l)
            jm, jo = jack_of(d, travel, rack), jack_of(d, travel, rack, True)
            close(n[0], jm * mod[1], where + " jacking")
            close(n[1], jm * mod[1] + jo * oth[1], where + " axle jacking")
            close(n[2], jm, where + " jacking per N")
    for k in ("A-D", "A-E", "tie-rod", "spring", "A", "B", "D", "E", "B0"):
        if k not in seen:
            fail("%s: %s not printed" % (where, k))


def check_loads_table(d, data, where):
    travel, rack, blocks_ = data
    for names, rows in blocks_:
        for j, name in enumerate(names):
            mod, oth = USER.get(name) or standard_case(d, name)
            a = statics(d, travel, rack, mod)
            o = statics(d, travel, rack, oth, mirror=True)
            for label, vals in rows:
                v = None
                if label in ("A-D", "A-E", "tie-rod", "spring"):
                    v = a[label]
                elif label.startswith("|") and label.strip("|") in a["joints"]:
                    v = M.norm(a["joints"][label.strip("|")])
                elif label == "side load":
                    v = a["side"]
                elif label == "rack":
                    v = a["rack"] + o["rack"]
                elif label.startswith("load F"):
                    v = mod["xyz".index(label[-1])]
                if v is not None:
                    close(vals[j], v, "%s %s %s" % (where, name, label))


USER = {}  # the cases of your own the scripts define: name -> (this wheel, other)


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


def loads_designs():
    USER["kerb"] = ([2000.0, -6000.0, 5000.0, 150.0, "wheel-centre"],) * 2
    inboard = with_(peugeot(), brakes="inboard")
    suv_s = with_point(with_point(suv(), "S", (20, -150, -175)), "S0", (20, -190, 250))
    return [peugeot()] * 3 + [inboard] + [suv_s] * 2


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
    "loads": loads_designs,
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
            {"pose": check_pose, "table": check_table, "csv": check_csv, "loads": check_loads_full,
             "loads-table": check_loads_table}[kind](d, data, where)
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
