"""The validation studies of tests/validation/Allrun: every case of the validation ladder (the
project's README, "Validation") at three or more resolutions, coarsest first.

A study runs a case (a tutorial or a folder of tests/validation) once per resolution, with the
edits of that resolution made by sphdemDictionary after the case's Allclean. The errors are the
ones the case's own scripts measure and record (sphdemPost.record, postProcessing/validation.csv),
with the bounds those scripts hold them to; `plot` names the errors drawn against wall time.
`selfConvergence` compares a time series of every run with the finest run's (the reference of a
case without measurements, and a measure of what resolution still changes).
The quick flavour (Allrun -quick, in CI) runs one resolution of each study, `quick`: the coarsest,
unless it breaks the case's bounds, which were written for the case's own resolution; then that
one (the full report shows by how much the coarser one misses). With `quickEdits` if that run is
made shorter. It fails on a broken bound or a failed run.
"""
from dataclasses import dataclass, field


@dataclass
class Resolution:
    label: str                      # as the table shows it, e.g. "a/20"
    edits: dict                     # {(file, entry): value} set with sphdemDictionary


@dataclass
class SelfConvergence:
    csv: str                        # a time series every run writes, relative to the case
    columns: tuple                  # (time column, value columns...) by header name
    unit: str = "m"


@dataclass
class Study:
    name: str
    title: str
    reference: str
    source: str                     # the case, relative to the project
    resolutions: list
    plot: tuple                     # recorded quantities drawn against wall time
    run: str = "./Allrun"           # shell command run in the copy of the case
    check: str = ""                 # a check run after it (tests/tutorials/check_<name>.py)
    selfConvergence: SelfConvergence = None
    notes: str = ""
    common: dict = field(default_factory=dict)  # edits made at every resolution
    quick: int = 0                  # the resolution Allrun -quick runs
    quickEdits: dict = field(default_factory=dict)


def spacings(file, entry, values, labels, extra=None):
    """Resolutions that set one spacing entry (and `extra(value)`, more edits per spacing)."""
    return [Resolution(label, {(file, entry): value, **(extra(value) if extra else {})})
            for value, label in zip(values, labels)]


def inletBuffer(inlet, floor, dx, top):
    """An inlet buffer 4 layers deep behind x = 0 (the kernel support is 2.6 spacings) up to `top`,
    over a floor slab that reaches 4 layers beyond it (its 0.05 m depth is 4 or more layers)."""
    return {("constant/openBoundaries", f"inlets/{inlet}/buffer/min"): f"({-4 * dx:.8g} 0)",
            ("constant/openBoundaries", f"inlets/{inlet}/buffer/max"): f"(0 {top})",
            (particles, f"regions/{floor}/geometry/min"): f"({-8 * dx:.8g} -0.05)"}


particles = "system/createParticlesDict"
a = 0.05715  # the dam break's column width [m]

STUDIES = [
    Study("hydrostaticTank", "Hydrostatic tank", "analytic: p = rho g (H - y)", "tutorials/hydrostaticTank",
          spacings(particles, "spacing", [0.005, 0.0035714286, 0.0025, 0.0017857143], ["H/20", "H/28", "H/40", "H/56"]),
          plot=("pressure L2 (conservative)", "pressure L2 (corrected)", "velocity (conservative)"), quick=2,
          notes="Still water for 1 s, with the default (conservative) pressure gradient and with the "
                "corrected one; errors relative to rho g H and sqrt(g H)."),
    Study("damBreak", "Dam break", "Martin & Moyce (1952), front Z(T) and residual height H(tau)", "tutorials/damBreak",
          spacings(particles, "spacing", [a / 20, a / 28, a / 40, a / 56], ["a/20", "a/28", "a/40", "a/56"]),
          plot=("front rms shifted", "front rms unshifted"), quick=2,
          common={("system/controlDict", "endTime"): 0.2},
          selfConvergence=SelfConvergence("postProcessing/damBreak/front.csv", ("T", "Z"), "a"),
          notes="To t = 0.2 s (T = 3.7). The front error is over 1 <= T <= 3, unshifted and after the "
                "best constant time shift (the experiment's gate release; see doc/isph.md). At the tutorial's "
                "maxCo 0.4 the coarser runs' volume drifts past the 1% written for a/40 (measured a/20 1.27%, "
                "a/28 0.98%; 0.48% at a/20 with maxCo 0.1), so -quick runs a/40."),
    Study("damBreakImpact", "Dam break against a far wall", "wall-probe noise and impact peak between resolutions",
          "tests/validation/damBreakImpact",
          spacings(particles, "spacing", [0.01, 0.0075, 0.005], ["H/30", "H/40", "H/60"]),
          plot=("wall-probe noise", "impact peak (3 mm probe)"), quick=2,
          notes="A column 0.6 m wide and H = 0.3 m high in a tank 1.61 m long (the geometry of Lobovsky et al. "
                "2014), to tau = t sqrt(g/H) = 6. The noise is the standard deviation of the far-wall probes' p "
                "about their running mean over delta tau = 0.1 for 3.5 <= tau <= 5.5; the impact peak, at the "
                "3 mm probe, should agree between the two finer resolutions to 25%."),
    Study("poiseuille", "Plane Poiseuille flow (periodic)", "analytic: u(y) = F/(2 nu) y (L - y)", "tests/validation/poiseuille",
          spacings(particles, "spacing", [0.001, 0.00066666667, 0.0005, 0.00033333333], ["L/10", "L/15", "L/20", "L/30"],
                   lambda dx: {(particles, "regions/bottom/geometry/min"): f"(0 {-3 * dx:.8g})",
                               (particles, "regions/top/geometry/max"): f"(0.006 {0.01 + 3 * dx:.8g})",
                               ("constant/domainProperties", "min"): f"(0 {-4 * dx:.8g})",
                               ("constant/domainProperties", "max"): f"(0.006 {0.01 + 4 * dx:.8g})"}),
          plot=("profile",), quick=2,
          notes="Three wall layers at every resolution; the periodic length, 6 mm, holds a whole number of spacings."),
    Study("porousHydrostatic", "Porous hydrostatics", "analytic: grad p = rho g in and above a bed", "tests/validation/porousHydrostatic",
          spacings(particles, "spacing", [0.005, 0.0035714286, 0.0025], ["H/20", "H/28", "H/40"],
                   lambda dx: {("system/setPorosityDict", "regions/bed/transitionWidth"): 2 * dx}),
          plot=("pressure L2", "pressure gradient bed"), quick=2,
          notes="The bed's porosity ramps over two spacings, as the case sets it (over one, at H/20, the "
                "water goes unstable at the bed's face by 0.3 s and the energy guard stops the run)."),
    Study("packedBed", "Ergun packed bed and fluidisation onset", "Ergun (1952); (1 - eps)(rho_s - rho_f) g",
          "tests/validation/packedBed",
          spacings(particles, "spacing", [0.004, 0.003, 0.002], ["4 mm", "3 mm", "2 mm"],
                   lambda dx: {(particles, "regions/left/geometry/min"): f"({-3 * dx:.8g} 0)",
                               (particles, "regions/right/geometry/max"): f"({0.06 + 3 * dx:.8g} 0.18)",
                               ("constant/domainProperties", "min"): f"({-3 * dx:.8g} 0)",
                               ("constant/domainProperties", "max"): f"({0.06 + 3 * dx:.8g} 0.18)"}),
          plot=("Ergun gradient from the taps", "Ergun gradient from the momentum"), quick=1,
          notes="Beads of 2.7 mm held at 0.9 and lifted at 1.1 of the fluidising drive; the water's spacing varies, "
                "with three layers of side wall. At 4 mm, coarser than the beads, the interior slope reads 1.6-11% "
                "off Ergun against its 10% bound as round-off changes (a standard error of 3.5%), so -quick runs "
                "the case's own 3 mm."),
    Study("porousDamBreak", "Porous dam break", "Liu et al. (1999), free surface at t = 0.2 ... 2.2 s",
          "tutorials/porousDamBreak",
          spacings(particles, "spacing", [0.01, 0.0075, 0.005], ["10 mm", "7.5 mm", "5 mm"],
                   lambda dx: {("system/setPorosityDict", "regions/dam/transitionWidth"): dx}),
          check="tests/tutorials/check_porousDamBreak.py",
          plot=("mean RMS vanGent", "mean RMS Ergun"),
          notes="Two resistance closures (van Gent, Ergun); the dam's porosity ramps over one spacing."),
    Study("grainSettling", "Single grain settling (d = 100 um, water)", "Stokes and Di Felice drag: the ODE",
          "tests/validation/grainSettling",
          spacings(particles, "spacing", [2e-4, 1.4e-4, 1e-4, 0.7e-4], ["2 d", "1.4 d", "d", "0.7 d"]),
          plot=("terminal velocity Stokes.oneWay", "terminal velocity DiFelice.oneWay"), quick=2),
    Study("hinderedSettling", "Hindered settling", "Di Felice (1994), the uniform suspension", "tests/validation/hinderedSettling",
          spacings(particles, "spacing", [0.004, 0.003, 0.002], ["4 mm", "3 mm", "2 mm"]),
          plot=("speed ratio eps 0.7 / 0.9", "settling speed eps 0.9"), quick=1,
          notes="Beads of 2.7 mm at porosity 0.9, 0.8 and 0.7; the water's spacing varies."),
    Study("granularCollapse", "Granular column collapse (DEM)", "Lube et al. (2005) scaling laws",
          "tutorials/granularCollapse",
          [Resolution(label, {(particles, "regions/column/distribution/min"): 0.0025 * s,
                              (particles, "regions/column/distribution/max"): 0.0035 * s,
                              # the column's top: the grains within 3 of the largest diameters of the wall
                              ("system/controlDict", "functions/columnTop/box/max"): f"({0.0105 * s:.6g} 1)"})
           for s, label in ((1.4, "d = 4.2 mm"), (1.0, "d = 3 mm"), (0.8, "d = 2.4 mm"))],
          check="tests/tutorials/check_granularCollapse.py",
          plot=("runout a = 1", "runout a = 4"),
          notes="Aspect ratios 0.5, 1, 2, 4 with the columns' sizes fixed: the grains' mean diameter is the resolution."),
    Study("gateCollapse", "Gate collapse with glass beads", "Sun, Sakai & Yamada (2013): self-convergence to the finest run",
          "tutorials/gateCollapse",
          spacings(particles, "spacing", [0.004, 0.003, 0.002], ["4 mm", "3 mm", "2 mm"]),
          run=". \"$SPHDEM_PROJECT_DIR/tutorials/RunFunctions\" && runApplication createParticles && runApplication isphDem && /usr/bin/python3 postProcess.py . > log.postProcess",
          common={("system/controlDict", "endTime"): 0.3},
          plot=("airborne beads above the water",), quick=1,
          quickEdits={("system/controlDict", "endTime"): 0.2},
          selfConvergence=SelfConvergence("postProcessing/gateCollapse/fronts_base.csv", ("t", "waterFront", "beadFront")),
          notes="7920 beads of 2.7 mm at every water spacing, to 0.3 s (the fronts reach the far wall at 0.32 s; "
                "the quick flavour stops at 0.2 s, as the test suite does). "
                "The paper's measured fronts are not in the project: the reference is the finest run."),
    Study("openChannel", "Open channel (velocity inlet, outlet)", "U H of the inflow, depth H", "tests/validation/openChannel",
          spacings(particles, "spacing", [0.00625, 0.005, 0.0035714286], ["H/8", "H/10", "H/14"],
                   lambda dx: inletBuffer("upstream", "bed", dx, 0.2)),
          plot=("discharge outlet", "depth"),
          notes="The inlet's buffer is 4 spacings deep at every resolution."),
    Study("weirOverflow", "Broad-crested weir (level inlet, outlet)", "critical flow on the crest (Bos 1976)",
          "tests/validation/weirOverflow",
          spacings(particles, "spacing", [0.0125, 0.01, 0.0071428571], ["h/8", "h/10", "h/14"],
                   lambda dx: inletBuffer("sea", "floor", dx, 0.4)),
          plot=("outflow against inflow",), quick=1,
          notes="The inlet's buffer is 4 spacings deep at every resolution."),
]
