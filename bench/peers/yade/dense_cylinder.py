# Benchmark case "dense-cylinder" (issue 2, item 5) for YADE 2023.02 (Debian package `yade`).
#   yade -j1 -n -x dense_cylinder.py 5000 [timed_steps]      (one thread, no GUI, exit at end)
# Same stages as ../liggghts/in.dense-cylinder: (1) N spheres, diameters uniform in 4.75-12.5 mm,
# 2650 kg/m3, placed without overlap in a 150 mm cylinder at a solid fraction of 0.25;
# (2) settled under gravity; (3) a top plate moves down at 0.25 m/s until it carries 10 kPa;
# (4) the plate is held, 1000 steps relax, then `timed` steps are timed with time.time() around
# O.run(timed, True). The last line printed is "DENSE N=... wall_s=... particle_steps_per_s=...".
#
# Contact: FrictMat + Ip2_FrictMat_FrictMat_FrictPhys + Law2_ScGeom_FrictPhys_CundallStrack:
# linear normal and tangential springs, Coulomb friction 0.5, no dashpot (the law has none), so
# energy leaves through Cundall local damping 0.3 (NewtonIntegrator.damping) only.
# Ip2 derives k_n = 2 E R1 R2 / (R1 + R2) (equal young on both sides), so k_n = E R for a pair
# of equal radii R. young = k_n / R_mean = 2.0e4 / 4.3125e-3 = 4.638e6 Pa gives k_n = 2.0e4 N/m
# for the mean pair (two 8.625 mm spheres); the smallest pair gets 1.1e4, the largest 2.9e4 N/m.
# FrictMat.poisson is the ratio k_t / k_n here: 2/7. Walls (Wall, Facet) see R1 = 2 R_sphere,
# i.e. k_n = 4/3 E R: 2.7e4 N/m for a mean sphere.

import math
import random
import sys
import time

from yade import geom, pack, utils

args = [a for a in sys.argv[1:] if not a.endswith(".py")]
N = int(args[0]) if len(args) > 0 else 5000
TIMED = int(args[1]) if len(args) > 1 else 5000

R = 0.075  # cylinder inner radius [m]
D_MIN, D_MAX = 4.75e-3, 12.5e-3
R_MEAN = (D_MIN + D_MAX) / 4.0
KN = 2.0e4
RHO = 2650.0
DT = 2.0e-5
P_PLATE = 1.0e4  # plate pressure that ends compression [Pa]
V_PLATE = 0.25  # plate speed during compression [m/s]
F_PLATE = P_PLATE * math.pi * R**2
V_MEAN = math.pi / 6.0 * (D_MAX**4 - D_MIN**4) / (4.0 * (D_MAX - D_MIN))
R_INS = R - 0.0005
H_INS = N * V_MEAN / (0.25 * math.pi * R_INS**2)

mat = O.materials.append(
    FrictMat(young=KN / R_MEAN, poisson=2.0 / 7.0, frictionAngle=math.atan(0.5), density=RHO)
)

# (1) Random sequential placement in the enclosing box (makeCloud: radii uniform in
# R_MEAN (1 +- fuzz)), keep the spheres wholly inside the cylinder, draw N of them at random
# (makeCloud may order by size).
rng = random.Random(5330)
cloud = pack.SpherePack()
cloud.makeCloud(
    (-R_INS, -R_INS, 0.0005),
    (R_INS, R_INS, H_INS),
    rMean=R_MEAN,
    rRelFuzz=(D_MAX - D_MIN) / (D_MAX + D_MIN),
    num=int(N / 0.6),
    seed=5330,
)
inside = [(c, r) for c, r in cloud if math.hypot(c[0], c[1]) <= R_INS - r]
if len(inside) < N:
    raise SystemExit("only %d of %d spheres placed; raise the insertion height" % (len(inside), N))
spheres = rng.sample(inside, N)
sphere_ids = O.bodies.append([utils.sphere(c, r, material=mat) for c, r in spheres])

# Cylinder mantle of 64 facets pairs (chord sag 0.09 mm), flat bottom as a Wall.
mantle = geom.facetCylinder(
    (0, 0, H_INS / 2 + 0.01), R, H_INS + 0.02, segmentsNumber=64, wallMask=4, material=mat
)
O.bodies.append(mantle)
O.bodies.append(utils.wall(0.0, axis=2, sense=1, material=mat))

O.engines = [
    ForceResetter(),
    # verletDist 1 mm: pairs are found up to 2 mm apart, as LIGGGHTS' 2 mm skin.
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Facet_Aabb(), Bo1_Wall_Aabb()], verletDist=1.0e-3),
    InteractionLoop(
        [Ig2_Sphere_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()],
        [Ip2_FrictMat_FrictMat_FrictPhys()],
        [Law2_ScGeom_FrictPhys_CundallStrack()],
    ),
    NewtonIntegrator(damping=0.3, gravity=(0, 0, -9.81)),
]
O.dt = DT


def translational_ke():
    return sum(0.5 * O.bodies[i].state.mass * O.bodies[i].state.vel.squaredNorm() for i in sphere_ids)


# (2) settling: free-fall time of the column plus 0.05 s, then until the mean kinetic energy per
# sphere is below 1e-7 J, at most 20 x 1000 steps more.
O.run(int(math.ceil((math.sqrt(2.0 * H_INS / 9.81) + 0.05) / DT)), True)
for _ in range(20):
    if translational_ke() / N < 1.0e-7:
        break
    O.run(1000, True)
print("settled at step %d, KE/N = %.3g J" % (O.iter, translational_ke() / N))

# (3) compression by a top plate, starting 5 mm above the highest sphere but no higher than the
# top of a bed at solid fraction 0.5 (a sphere still bouncing high above the bed would otherwise
# leave the plate pushing air for a long time).
V_SOLID = sum(4.0 / 3.0 * math.pi * r**3 for _, r in spheres)
z_top = max(O.bodies[i].state.pos[2] + O.bodies[i].shape.radius for i in sphere_ids) + 0.005
print("highest sphere top + 5 mm: %.4f m" % z_top)
z_top = min(z_top, V_SOLID / (0.5 * math.pi * R**2))
plate = O.bodies[O.bodies.append(utils.wall(z_top, axis=2, sense=-1, material=mat))]
plate.state.vel = (0, 0, -V_PLATE)
force = 0.0
for _ in range(400):
    O.run(250, True)
    force = abs(O.forces.f(plate.id)[2])
    if force > F_PLATE:
        break
plate.state.vel = (0, 0, 0)
print("compressed at step %d, plate z = %.4f m, force %.1f N" % (O.iter, plate.state.pos[2], force))

# (4) dense phase with the plate held: relax, then the timed run
O.run(1000, True)
t0, c0 = time.time(), time.process_time()
O.run(TIMED, True)
wall_s = time.time() - t0
cpu_s = time.process_time() - c0  # below wall_s when other jobs take the core

ids = set(sphere_ids)
pairs = sum(1 for i in O.interactions if i.isReal and i.id1 in ids and i.id2 in ids)
phi = V_SOLID / (math.pi * R**2 * plate.state.pos[2])
print(
    "DENSE N=%d steps=%d wall_s=%.3f cpu_s=%.3f particle_steps_per_s=%.4g plate_z_m=%.4f plate_force_N=%.1f "
    "solid_fraction=%.4f contacts_per_particle=%.3f"
    % (N, TIMED, wall_s, cpu_s, N * TIMED / wall_s, plate.state.pos[2], abs(O.forces.f(plate.id)[2]), phi, 2.0 * pairs / N)
)
