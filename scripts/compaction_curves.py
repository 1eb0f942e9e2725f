"""Helpers the compaction-curve scripts share: a laboratory SGC curve's mean of replicates and the
slope of %G_mm against log10 N. The files themselves are read by the hmadem Python module."""
import math


def lab_mean(hmadem, path):
    """The laboratory CSV (gyrations,gmm_pct; replicates as repeated rows): gyrations in order and
    the mean %G_mm of the replicates at each."""
    lab = hmadem.read_csv(path)
    by_n = {}
    for n, g in zip(lab["gyrations"], lab["gmm_pct"]):
        by_n.setdefault(int(n), []).append(float(g))
    ns = sorted(by_n)
    return ns, [sum(by_n[n]) / len(by_n[n]) for n in ns]


def slope_per_decade(ns, gmm):
    """Least-squares slope of %G_mm against log10 N (points per decade) over the points given, all
    of them at N ≥ 1; None for fewer than two distinct N."""
    xs = [math.log10(n) for n in ns]
    if len(xs) < 2:
        return None
    mx, my = sum(xs) / len(xs), sum(gmm) / len(gmm)
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, gmm)) / sxx if sxx > 0 else None
