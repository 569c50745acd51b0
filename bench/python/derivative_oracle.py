"""The expected values of the benchmark's derivative rows, computed independently of every
contestant: an mpmath transcription of the reference's InverseDynamics (Eqs. 8.50-8.54, the
same transforms T_{i,i-1} = e^{-[A_i] theta_i} M_{i,i-1}^{-1}, Ftip = 0) at 34 significant
digits, differentiated by central differences, written by bench/python/make_states.py.

- dtau/dtheta: step 1e-12 (truncation error ~1e-24 times the third derivative, rounding
  ~1e-22: both far below the 1e-9 check);
- dtau/ddtheta: InverseDynamics is quadratic in the rates, so a central difference is exact
  for any step: step 1;
- ForwardDynamics: M(theta) column by column (InverseDynamics with g = 0, rates 0, ddtheta =
  e_k), h = InverseDynamics(theta, dtheta, 0), ddtheta = M^-1 (tau - h) and M^-1 in mpmath;
  then, from ID(theta, dtheta, FD(theta, dtheta, tau)) = tau (docs/SPEC.md section 10),
  dddtheta/dtheta = -M^-1 dID/dtheta and dddtheta/ddtheta = -M^-1 dID/ddtheta at that ddtheta,
  the ID derivatives by the central differences above; dddtheta/dtau = M^-1.

Plain lists of mpf (a 4x4 transform as a rotation and a translation; [Ad_T], [ad_V] and
their transposes applied to 6-vectors without forming 6x6 matrices): mpmath's matrix type
would be several times slower, and the whole file takes minutes as it is.
"""
import mpmath
from mpmath import mp, mpf

DPS = 34
STEP = mpf("1e-12")


def _mat3(m):
    return [[mpf(m[i][j]) for j in range(3)] for i in range(3)]


def _mm3(a, b):
    return [[a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j] for j in range(3)] for i in range(3)]


def _mv3(a, x):
    return [a[i][0] * x[0] + a[i][1] * x[1] + a[i][2] * x[2] for i in range(3)]


def _tv3(a, x):  # a^T x
    return [a[0][i] * x[0] + a[1][i] * x[1] + a[2][i] * x[2] for i in range(3)]


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _add(*xs):
    return [sum(c) for c in zip(*xs)]


def _scale(s, x):
    return [s * c for c in x]


def _tinv(t):
    r, p = t
    rt = [[r[j][i] for j in range(3)] for i in range(3)]
    return rt, _scale(-1, _mv3(rt, p))


def _tmul(a, b):
    return _mm3(a[0], b[0]), _add(_mv3(a[0], b[1]), a[1])


def _ad_twist(t, x):  # [Ad_T] x, x = [w; v]
    r, p = t
    w = _mv3(r, x[:3])
    return w + _add(_cross(p, w), _mv3(r, x[3:]))


def _ad_t_wrench(t, f):  # [Ad_T]^T f, f = [m; f]
    r, p = t
    return _tv3(r, _add(f[:3], _scale(-1, _cross(p, f[3:])))) + _tv3(r, f[3:])


def _ad(v, x):  # [ad_V] x
    return _cross(v[:3], x[:3]) + _add(_cross(v[3:], x[:3]), _cross(v[:3], x[3:]))


def _ad_t(v, f):  # [ad_V]^T f
    return _scale(-1, _add(_cross(v[:3], f[:3]), _cross(v[3:], f[3:]))) + _scale(-1, _cross(v[:3], f[3:]))


def _g6(g, x):
    return [sum(g[i][j] * x[j] for j in range(6)) for i in range(6)]


def _exp6(s, t):
    """MatrixExp6(VecTose3(s * t)) as the reference computes it (Rodrigues, Eq. 3.88)."""
    w = s[:3]
    nw = mpmath.sqrt(w[0] ** 2 + w[1] ** 2 + w[2] ** 2)
    phi = nw * t
    u = _scale(1 / nw, w)
    v = _scale(1 / nw, s[3:])
    k = [[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]]
    k2 = _mm3(k, k)
    sn, cs = mpmath.sin(phi), mpmath.cos(phi)
    eye = [[mpf(int(i == j)) for j in range(3)] for i in range(3)]
    r = [[eye[i][j] + sn * k[i][j] + (1 - cs) * k2[i][j] for j in range(3)] for i in range(3)]
    g = [[phi * eye[i][j] + (1 - cs) * k[i][j] + (phi - sn) * k2[i][j] for j in range(3)] for i in range(3)]
    return r, _mv3(g, v)


class Chain:
    """The robot in mpmath: the reference's constant parts of InverseDynamics, once
    (A_i = [Ad_{M_{0,i}^-1}] S_i, M_{i-1,i}^-1, G_i)."""

    def __init__(self, Mlist, Glist, Slist):
        n = len(Glist)
        self.n = n
        tr = lambda m: (_mat3(m), [mpf(m[i][3]) for i in range(3)])  # noqa: E731
        self.minv = [_tinv(tr(m)) for m in Mlist]  # TransInv(Mlist[i]), i = 0..n
        self.G = [[[mpf(x) for x in row] for row in g] for g in Glist]
        mi = ([[mpf(int(i == j)) for j in range(3)] for i in range(3)], [mpf(0)] * 3)
        self.A = []
        for i in range(n):
            mi = _tmul(mi, tr(Mlist[i]))
            s = [mpf(Slist[r][i]) for r in range(6)]
            self.A.append(_ad_twist(_tinv(mi), s))

    def rnea(self, th, dth, ddth, g):
        """InverseDynamics(th, dth, ddth, g, Ftip = 0, ...) of the reference, Eqs. 8.50-8.54."""
        n = self.n
        v = [mpf(0)] * 6
        vd = [mpf(0)] * 3 + [-mpf(x) for x in g]
        ts, vs, vds = [], [], []
        for i in range(n):
            a = self.A[i]
            t = _tmul(_exp6(a, -th[i]), self.minv[i])
            v = _add(_ad_twist(t, v), _scale(dth[i], a))
            vd = _add(_ad_twist(t, vd), _scale(ddth[i], a), _scale(dth[i], _ad(v, a)))
            ts.append(t)
            vs.append(v)
            vds.append(vd)
        ts.append(self.minv[n])
        f = [mpf(0)] * 6
        tau = [None] * n
        for i in range(n - 1, -1, -1):
            gv = _g6(self.G[i], vs[i])
            f = _add(_ad_t_wrench(ts[i + 1], f), _g6(self.G[i], vds[i]), _scale(-1, _ad_t(vs[i], gv)))
            tau[i] = sum(x * y for x, y in zip(f, self.A[i]))
        return tau

    def central(self, fun, x, h):
        """Columns k of the central difference (fun(x + h e_k) - fun(x - h e_k)) / 2h."""
        cols = []
        for k in range(len(x)):
            xp, xm = list(x), list(x)
            xp[k] += h
            xm[k] -= h
            cols.append([(p - m) / (2 * h) for p, m in zip(fun(xp), fun(xm))])
        return [[cols[k][i] for k in range(len(x))] for i in range(len(x))]  # (i, k) = d out_i / d x_k

    def id_derivatives(self, th, dth, ddth, g):
        dq = self.central(lambda q: self.rnea(q, dth, ddth, g), th, STEP)
        # InverseDynamics is quadratic in the rates: a central difference is exact for any step.
        dv = self.central(lambda v: self.rnea(th, v, ddth, g), dth, mpf(1))
        return dq, dv

    def fd_derivatives(self, th, dth, tau, g):
        n = self.n
        zero = [mpf(0)] * n
        m = mpmath.matrix(n, n)
        for k in range(n):
            e = [mpf(int(i == k)) for i in range(n)]
            col = self.rnea(th, zero, e, [0, 0, 0])
            for i in range(n):
                m[i, k] = col[i]
        h = self.rnea(th, dth, zero, g)
        minv = mpmath.inverse(m)
        acc = minv * mpmath.matrix([mpf(t) - hh for t, hh in zip(tau, h)])
        acc = [acc[i] for i in range(n)]
        dq, dv = self.id_derivatives(th, dth, acc, g)
        mul = lambda a: [[-sum(minv[i, j] * a[j][k] for j in range(n)) for k in range(n)] for i in range(n)]  # noqa: E731
        return mul(dq), mul(dv), [[minv[i, k] for k in range(n)] for i in range(n)], acc
