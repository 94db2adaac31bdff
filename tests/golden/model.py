"""model.py - an independent kinematic model, to check the golden files.

NOT part of `make check` (the committed tests need no python).  It is the
hand computation behind the expected outputs in tests/golden/*.out: the
design-pose statics in closed form, and every other pose by a Gauss-Newton
solve on the upright's six pose coordinates (rotation vector and position),
with the joint constraints written directly from the mechanism:

  MacPherson: |A-D|, |A-E| fixed (lower arm revolute about D-E), the strut
    axis (rigid in the upright) passes through C0, |B-B0| fixed, and the
    contact patch rises by the requested travel.
  Double wishbone: |A-D|, |A-E| fixed, C on its circle about the upper arm
    axis through C0 parallel to D-E, |B-B0| fixed, travel.

No code is shared with the C solver, which uses a closed-form chain with a
scalar Newton iteration on the lower-arm angle instead.  Characteristics
follow ISO 8855 as README.md states them.
"""
import math
import re


def sub(a, b): return [a[i] - b[i] for i in range(3)]
def add(a, b): return [a[i] + b[i] for i in range(3)]
def scale(a, k): return [a[i] * k for i in range(3)]
def dot(a, b): return sum(a[i] * b[i] for i in range(3))
def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
def norm(a): return math.sqrt(dot(a, a))
def unit(a): return scale(a, 1.0 / norm(a))
def dist(a, b): return norm(sub(a, b))


def rodrigues(w):
    th = norm(w)
    if th < 1e-300:
        return [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    k = scale(w, 1 / th)
    c, s, v = math.cos(th), math.sin(th), 1 - math.cos(th)
    x, y, z = k
    return [[c + x * x * v, x * y * v - z * s, x * z * v + y * s],
            [y * x * v + z * s, c + y * y * v, y * z * v - x * s],
            [z * x * v - y * s, z * y * v + x * s, c + z * z * v]]


def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def apply(m, v): return [sum(m[i][k] * v[k] for k in range(3)) for i in range(3)]


def solve_linear(a, b):
    """Gaussian elimination with partial pivoting; a is n x n."""
    n = len(b)
    m = [row[:] + [b[i]] for i, row in enumerate(a)]
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(m[r][c]))
        if abs(m[p][c]) < 1e-300:
            raise ZeroDivisionError("singular")
        m[c], m[p] = m[p], m[c]
        for r in range(c + 1, n):
            f = m[r][c] / m[c][c]
            for k in range(c, n + 1):
                m[r][k] -= f * m[c][k]
    x = [0.0] * n
    for r in range(n - 1, -1, -1):
        x[r] = (m[r][n] - sum(m[r][k] * x[k] for k in range(r + 1, n))) / m[r][r]
    return x


class Design:
    """A design as a preset file builds it (the commands the presets use)."""

    def __init__(self):
        self.kind = "macpherson"
        self.pt = {}
        self.radius = 300.0
        self.camber0 = self.toe0 = 0.0
        self.fwd, self.out, self.side = -1, 1, "right"
        self.track, self.centre = 0.0, 0.0
        self.settings = {}

    @staticmethod
    def preset(path):
        d = Design()
        for line in open(path):
            w = line.split("#")[0].split()
            if not w:
                continue
            if w[0] == "type":
                d.kind = w[1]
            elif w[0] == "point":
                d.pt[w[1]] = [float(x) for x in w[2:5]]
            elif w[0] == "set":
                d.set(w[1], w[2])
        return d

    def set(self, name, value):
        self.settings[name] = value
        if name == "forward": self.fwd = 1 if value == "+x" else -1
        elif name == "outward": self.out = 1 if value == "+y" else -1
        elif name == "side": self.side = value
        elif name == "radius": self.radius = float(value)
        elif name == "static-camber": self.camber0 = float(value)
        elif name == "static-toe": self.toe0 = float(value)
        elif name == "track": self.track = 0.0 if value == "auto" else float(value)
        elif name == "centre": self.centre = float(value)

    def copy(self):
        d = Design()
        d.__dict__.update({k: (dict(v) if isinstance(v, dict) else v) for k, v in self.__dict__.items()})
        return d

    def track_value(self):
        return self.track if self.track > 0 else 2 * abs(self.pt["P"][1] - self.centre)

    def fwd_v(self): return [self.fwd, 0, 0]
    def out_v(self): return [0, self.out, 0]


class Model:
    def __init__(self, d):
        self.d = d
        p = d.pt
        self.A = p["A"]
        self.dAD, self.dAE = dist(p["A"], p["D"]), dist(p["A"], p["E"])
        self.ltie = dist(p["B"], p["B0"])
        t, c = math.radians(d.toe0), math.radians(d.camber0)
        h = add(scale(d.out_v(), math.cos(t)), scale(d.fwd_v(), math.sin(t)))
        self.spin0 = add(scale(h, math.cos(c)), [0, 0, -math.sin(c)])
        if d.kind == "macpherson":
            self.u0 = unit(sub(p["C0"], p["C"]))
        else:
            self.n = unit(sub(p["E"], p["D"]))
            rc = sub(p["C"], p["C0"])
            self.c_along = dot(rc, self.n)
            self.c_rad = norm(sub(rc, scale(self.n, self.c_along)))
        self.T0 = self.patch(p["P"], self.spin0)
        self.x = [0.0] * 6          # continuation state
        self.R = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]

    def patch(self, P, s):
        m = add([0, 0, -1], scale(s, s[2]))
        return add(P, scale(unit(m), self.d.radius))

    def place(self, x):
        """Upright points for pose coordinates x = (rotation vector, A)."""
        R = mat_mul(rodrigues(x[:3]), self.R)
        A = add(self.A, x[3:])
        q = {n: add(A, apply(R, sub(v, self.A))) for n, v in self.d.pt.items()
             if n in ("A", "B", "C", "P")}
        q["spin"] = apply(R, self.spin0)
        q["R"] = R
        return q

    def residual(self, x, travel, rack):
        p, q = self.d.pt, self.place(x)
        A = q["A"]
        B0 = add(p["B0"], [0, rack, 0])
        r = [dist(A, p["D"]) - self.dAD, dist(A, p["E"]) - self.dAE]
        if self.d.kind == "macpherson":
            u = apply(q["R"], self.u0)
            r += cross(sub(p["C0"], q["C"]), u)
        else:
            rc = sub(q["C"], p["C0"])
            al = dot(rc, self.n)
            r += [al - self.c_along, norm(sub(rc, scale(self.n, al))) - self.c_rad]
        r.append(dist(q["B"], B0) - self.ltie)
        r.append(self.patch(q["P"], q["spin"])[2] - self.T0[2] - travel)
        return r

    def newton(self, x, travel, rack):
        for _ in range(50):
            r = self.residual(x, travel, rack)
            if max(abs(v) for v in r) < 1e-11:
                return x
            J = []
            for j in range(6):
                h = 1e-7
                xp, xm = x[:], x[:]
                xp[j] += h
                xm[j] -= h
                rp, rm = self.residual(xp, travel, rack), self.residual(xm, travel, rack)
                J.append([(rp[i] - rm[i]) / (2 * h) for i in range(len(r))])
            JT = J                                   # J[j][i] = dr_i/dx_j
            N = [[sum(JT[a][i] * JT[b][i] for i in range(len(r))) for b in range(6)] for a in range(6)]
            g = [-sum(JT[a][i] * r[i] for i in range(len(r))) for a in range(6)]
            dx = solve_linear(N, g)
            x = [x[i] + dx[i] for i in range(6)]
        raise ArithmeticError("no convergence at travel %g rack %g" % (travel, rack))

    def solve(self, travel, rack, steps=None):
        """Continuation from the design pose in small steps (stays on the
        design's assembly branch)."""
        n = steps or max(1, int(math.ceil(max(abs(travel), abs(rack)) / 2.0)))
        x = [0.0] * 6
        for i in range(1, n + 1):
            x = self.newton(x, travel * i / n, rack * i / n)
        return x

    def charac(self, travel, rack):
        d, p = self.d, self.d.pt
        x = self.solve(travel, rack)
        q = self.place(x)
        s = q["spin"]
        fwd, out = d.fwd_v(), d.out_v()
        Q = p["C0"] if d.kind == "macpherson" else q["C"]
        k = unit(sub(Q, q["A"]))
        T = self.patch(q["P"], s)
        v = {"travel": travel, "rack": rack}
        v["camber"] = math.degrees(math.asin(-s[2]))
        v["toe"] = math.degrees(math.atan2(dot(s, fwd), dot(s, out)))
        v["steer"] = (v["toe"] - d.toe0) * (-1 if d.side == "left" else 1)
        v["track"] = dot(sub(T, self.T0), out)
        v["caster"] = math.degrees(math.atan2(-dot(k, fwd), k[2]))
        v["kpi"] = math.degrees(math.atan2(-dot(k, out), k[2]))
        # where the steering axis meets the ground (the patch's height)
        g = add(q["A"], scale(k, (T[2] - q["A"][2]) / k[2]))
        dd = sub(T, g)
        lat = unit([s[0], s[1], 0])                  # wheel's outward, level
        head = unit(cross(s, [0, 0, 1]))             # wheel's heading, level
        if dot(head, fwd) < 0:
            head = scale(head, -1)
        v["scrub"] = dot(dd, lat)
        v["trail"] = -dot(dd, head)
        # at the wheel centre's height: castor trail and kingpin offset
        gh = add(q["A"], scale(k, (q["P"][2] - q["A"][2]) / k[2]))
        dh = sub(q["P"], gh)
        v["hub_trail"] = -dot(dh, head)
        v["kp_offset"] = dot(dh, lat)
        # the contact patch's distance from the axis in the wheel's side view
        # (the plane of heading and up), by the 2-D cross product
        a2, t2, k2 = (dot(q["A"], head), q["A"][2]), (dot(T, head), T[2]), (dot(k, head), k[2])
        v["normal_trail"] = -((t2[0] - a2[0]) * k2[1] - (t2[1] - a2[1]) * k2[0]) / math.hypot(*k2)
        dp = sub(q["P"], p["P"])
        v["wc_x"], v["wc_y"], v["wc_z"] = dp
        v["wheelbase"] = dot(dp, fwd)
        # lower-arm angle about D->E
        uDE = unit(sub(p["E"], p["D"]))
        A0 = add(p["D"], scale(uDE, dot(sub(p["A"], p["D"]), uDE)))
        r1, r = sub(p["A"], A0), sub(q["A"], A0)
        v["arm"] = math.degrees(math.atan2(dot(cross(r1, r), uDE), dot(r1, r)))
        if d.kind == "macpherson":
            v["strut"] = dot(sub(p["C0"], q["C"]), apply(q["R"], self.u0))
        v["points"] = {"A": q["A"], "B": q["B"], "C": q["C"], "P": q["P"],
                       "B0": add(p["B0"], [0, rack, 0]), "patch": T}
        return v

    def velocity(self, travel, rack):
        """The upright's velocity state per mm of travel at fixed rack:
        (w, vA, points).  Implicit differentiation of the constraints at the
        solved pose, re-based there so that the rotation coordinates are the
        angular velocity: J dx = e_travel (least squares, J by central
        differences of the residuals: about 1e-9 of the lever arms)."""
        x = self.solve(travel, rack)
        saved = self.R
        self.R = mat_mul(rodrigues(x[:3]), self.R)
        x0 = [0.0, 0.0, 0.0] + x[3:]
        try:
            q = self.place(x0)
            r = self.residual(x0, travel, rack)
            J = []                                    # J[j][i] = dr_i/dx_j
            for j in range(6):
                h = 1e-4                              # rounding and truncation balance
                xp, xm = x0[:], x0[:]
                xp[j] += h
                xm[j] -= h
                rp, rm = self.residual(xp, travel, rack), self.residual(xm, travel, rack)
                J.append([(rp[i] - rm[i]) / (2 * h) for i in range(len(r))])
        finally:
            self.R = saved
        b = [0.0] * (len(r) - 1) + [1.0]
        N = [[sum(J[a][i] * J[c][i] for i in range(len(r))) for c in range(6)] for a in range(6)]
        g = [sum(J[a][i] * b[i] for i in range(len(r))) for a in range(6)]
        dx = solve_linear(N, g)
        return dx[:3], dx[3:], q

    def vehicle(self, travel, rack):
        """Instant centres, roll centre, anti-dive and anti-lift, written
        from their definitions (help roll-centre)."""
        d, p = self.d, self.d.pt
        v = {}
        line = {}
        for sign in (1, -1):
            if sign < 0 and rack == 0:
                line[-1] = line[1]
                break
            w, vA, q = self.velocity(travel, sign * rack)
            T = self.patch(q["P"], q["spin"])
            vT = add(vA, cross(w, sub(T, q["A"])))
            fv = self.view_centre(w, vT, T, 1)
            arm = self.arm_centre(q, T) if d.kind == "wishbone" else None
            line[sign] = (T, [-vT[2], vT[1]], arm)
            if sign > 0:
                sv = self.view_centre(w, vT, T, 0)
                v["fvic_y"], v["fvic_z"] = fv
                v["fvsa"] = math.hypot(fv[0] - T[1], fv[1] - T[2])
                v["svic_x"], v["svic_z"] = sv
                v["svsa"] = math.hypot(sv[0] - T[0], sv[1] - T[2])
                vs = self.vsettings()
                run = lambda a: (a[0] - sv[0]) * d.fwd          # rearward distance to the SVIC
                tan_t = (sv[1] - T[2]) / run(T)
                tan_p = (sv[1] - q["P"][2]) / run(q["P"])
                v["anti_dive"] = 100 * vs["brake-front"] * vs["wheelbase"] / vs["cg-height"] * (
                    tan_p if vs["brakes"] == "inboard" else tan_t)
                v["anti_lift"] = (100 * vs["wheelbase"] / vs["cg-height"] * tan_p
                                  if vs["front-driven"] in ("on", "1") else None)
                if arm:
                    v["arm_fvic_y"], v["arm_fvic_z"] = arm
        c = d.centre
        left = d.out if d.side == "left" else -d.out
        (Ta, da, arma), (Tb, db, armb) = line[1], line[-1]
        pa, pb = (Ta[1], Ta[2]), (2 * c - Tb[1], Tb[2])
        v["rc_height"], v["rc_lateral"] = self.meet(pa, da, pb, [-db[0], db[1]], c, left)
        if arma:
            ha = [arma[0] - pa[0], arma[1] - pa[1]]
            hb = [-(armb[0] - Tb[1]), armb[1] - Tb[2]]
            v["arm_rc"] = v["arm_rc_height"] = self.meet(pa, ha, pb, hb, c, left)[0]
        else:
            v["arm_fvic_y"] = v["arm_fvic_z"] = v["arm_rc"] = v["arm_rc_height"] = None
        return v

    def vsettings(self):
        s = {"wheelbase": "2500", "cg-height": "550", "brake-front": "0.7",
             "brakes": "outboard", "front-driven": "on"}
        s.update({k: v for k, v in self.d.settings.items() if k in s})
        for k in ("wheelbase", "cg-height", "brake-front"):
            s[k] = float(s[k])
        return s

    @staticmethod
    def view_centre(w, vT, T, front):
        """The point X = T + offset in the view plane through T (front: the
        y-z plane, else x-z) where the view's two velocity components of the
        upright vanish: v(X) = vT + w x (X - T), a 2 x 2 linear system."""
        axes = (1, 2) if front else (0, 2)
        e = [[1 if k == a else 0 for k in range(3)] for a in axes]
        cols = [cross(w, e[0]), cross(w, e[1])]
        m = [[cols[0][axes[0]], cols[1][axes[0]]], [cols[0][axes[1]], cols[1][axes[1]]]]
        ab = solve_linear(m, [-vT[axes[0]], -vT[axes[1]]])
        return T[axes[0]] + ab[0], T[axes[1]] + ab[1]

    def arm_centre(self, q, T):
        """Where the traces of the two arm planes in the plane x = T.x meet."""
        p = self.d.pt
        nl = cross(sub(p["E"], p["D"]), sub(q["A"], p["D"]))
        nu = cross(self.n, sub(q["C"], p["C0"]))
        rows = [[nl[1], nl[2]], [nu[1], nu[2]]]
        rhs = [dot(nl, q["A"]) - nl[0] * T[0], dot(nu, q["C"]) - nu[0] * T[0]]
        return tuple(solve_linear(rows, rhs))

    @staticmethod
    def meet(pa, da, pb, db, c, left):
        """Lines pa + s da and pb + u db (front view) meet at X: its height
        above the line through pa and pb, and its offset from y = c."""
        s, _ = solve_linear([[da[0], -db[0]], [da[1], -db[1]]], [pb[0] - pa[0], pb[1] - pa[1]])
        x = (pa[0] + s * da[0], pa[1] + s * da[1])
        g = unit([pb[0] - pa[0], pb[1] - pa[1], 0])
        n = (-g[1], g[0]) if g[0] >= 0 else (g[1], -g[0])
        return (x[0] - pa[0]) * n[0] + (x[1] - pa[1]) * n[1], (x[0] - c) * left

    def strut_ratio(self, travel, rack, h=1e-3):
        a, b = self.charac(travel + h, rack), self.charac(travel - h, rack)
        return (a["strut"] - b["strut"]) / (2 * h)

    def arm_rate(self, h=1e-3):
        """d(patch z)/d(arm angle) at design, mm/rad."""
        a, b = self.charac(h, 0), self.charac(-h, 0)
        return 2 * h / math.radians(a["arm"] - b["arm"])


NUM = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def nums(text):
    return [float(t) for t in NUM.findall(text)]
