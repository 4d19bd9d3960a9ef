"""Times scikit-fuzzy on the controller of conformance/exact/seed.fis (the same sets and rules,
written with skfuzzy.control) over the same fixed inputs as the other peers, and measures its
error against the exact reference grid. Part of benches/peers/run.sh (arguments: the grid,
the inputs file, the resolutions); prints one line per
output-universe resolution:  skfuzzy <points> <ns_per_inference> <max_abs_error_vs_exact_grid>
"""
import sys
import time

import numpy as np
import skfuzzy as fuzz
from skfuzzy import control as ctrl


def through(vertices, per_piece=20):
    """A universe with every vertex and `per_piece` points between neighbours."""
    pieces = [np.linspace(a, b, per_piece, endpoint=False) for a, b in zip(vertices, vertices[1:])]
    return np.concatenate(pieces + [np.array([vertices[-1]], dtype=float)])


def build(points):
    # Input universes contain every vertex of the input sets, so skfuzzy's linear interpolation
    # of input memberships is exact; the output universe is the resolution under test.
    angle = ctrl.Antecedent(through([-3.1416, -1, 0, 1, 3.1416]), "angle_error")
    distance = ctrl.Antecedent(through([0, 0.5, 1.5, 3, 6, 8, 25]), "distance")
    right = ctrl.Consequent(np.linspace(0.0, 10.0, points), "right_speed", defuzzify_method="centroid")
    left = ctrl.Consequent(np.linspace(0.0, 10.0, points), "left_speed", defuzzify_method="centroid")
    angle["N"] = fuzz.trimf(angle.universe, [-3.1416, -3.1416, 0])
    angle["Z"] = fuzz.trimf(angle.universe, [-1, 0, 1])
    angle["P"] = fuzz.trimf(angle.universe, [0, 3.1416, 3.1416])
    distance["Z"] = fuzz.trimf(distance.universe, [0, 0, 1.5])
    distance["M"] = fuzz.trimf(distance.universe, [0.5, 3, 6])
    distance["F"] = fuzz.trapmf(distance.universe, [3, 8, 25, 25])
    for out in (right, left):
        out["S"] = fuzz.trimf(out.universe, [0, 0, 3])
        out["M"] = fuzz.trimf(out.universe, [2, 5, 8])
        out["F"] = fuzz.trimf(out.universe, [6, 10, 10])
    a, d = ("N", "Z", "P"), ("Z", "M", "F")
    # seed.fis [Rules]: angle, distance -> right, left (1-based).
    table = [(1, 3, 2, 3), (1, 2, 2, 3), (1, 1, 1, 2), (2, 3, 3, 3), (2, 2, 2, 2),
             (2, 1, 1, 1), (3, 3, 3, 2), (3, 2, 3, 2), (3, 1, 3, 1)]
    s = ("S", "M", "F")
    rules = [ctrl.Rule(angle[a[i - 1]] & distance[d[j - 1]], (right[s[r - 1]], left[s[l - 1]]))
             for i, j, r, l in table]
    return ctrl.ControlSystemSimulation(ctrl.ControlSystem(rules))


def main():
    grid_path, inputs_path = sys.argv[1], sys.argv[2]
    resolutions = [int(x) for x in sys.argv[3:]] or [101, 1001]
    grid = np.loadtxt(grid_path, delimiter=",", skiprows=1)
    # The inputs of the other engines (`cargo bench --bench runtime -- --write-models`).
    inputs = [tuple(row) for row in np.loadtxt(inputs_path)]
    for points in resolutions:
        sim = build(points)

        def run(a, dist):
            sim.input["angle_error"] = a
            sim.input["distance"] = dist
            sim.compute()
            return sim.output["right_speed"], sim.output["left_speed"]

        err = 0.0
        for a, dist, r, l in grid:
            rr, ll = run(a, dist)
            err = max(err, abs(rr - r), abs(ll - l))
        t0 = time.perf_counter()
        for a, dist in inputs:
            run(a, dist)
        ns = (time.perf_counter() - t0) / len(inputs) * 1e9
        print(f"skfuzzy {points} {ns:.1f} {err:.3e}")


if __name__ == "__main__":
    main()
