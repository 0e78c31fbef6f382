# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# (ch-computing)=
# # How this book is computed
#
# The chapters state what the model computes; this appendix says how the computation is
# done and why it can be trusted to give the same numbers again: the integration engine
# and its check against a C transcription, the determinism of every result, the caches
# that let a rebuild skip work already done, the distribution of the regime maps and the
# search over the paper's readings, the provenance of the committed search, and the test
# suite. Speed figures are not quoted here: `make bench` prints them and
# `bench/RESULTS.md` keeps the last full run.

# %% tags=["parameters", "hide-input"]
quick = False             # nothing here depends on the resolution; kept for the book's runner

# %% tags=["hide-input"]
from gearmodel.model import ensemble
from gearmodel.paper import chapters, computing, readings
from gearmodel.viz import glue

run = chapters.check("12_computing", globals())
search = readings.load(readings.COMMITTED)
glue.text("computing-lanes", str(ensemble.LANES))

# %% [markdown]
# (sec-computing-engine)=
# ## The engine and its verification against C
#
# Every trajectory of the book is integrated by fixed-step RK4 in numba-compiled kernels
# (`gearmodel.dynamics`, the loop specialised once per right-hand side in
# `gearmodel.dynamics._specialise`). Two engines run the sweeps. The **direct** path
# integrates one trajectory at a time and is the reference. The **ensemble** engine
# (`gearmodel.model.ensemble`) advances blocks of {glue:md}`computing-lanes:myst`
# frequencies together on forcing
# tabulated once per number of steps per period $N$, its block kernels vectorised
# (512-bit registers where the processor has them; `gearmodel.dynamics.simd` declares
# their arrays free of aliasing and aligns their buffers). Models the tables cannot run
# (the perturbed ones, with the direct path's noise; the nearest-step sampling of
# {doc}`06_numerics` and of some readings of {doc}`11_readings`; exponents renormalised
# over more than one period) run on lanes too, with the forcing evaluated per lane and
# stage (`gearmodel.model.perturbed_lanes`, a vectorised sine and cosine in
# `gearmodel.dynamics.vmath`). Every diagram of the book is computed on the lanes: every
# sweep defaults to `engine="auto"`, the ensemble; `engine="direct"`, which evaluates the
# forcing at every RK4 stage one frequency at a time, gives the reference. The rotation
# numbers of {doc}`10_scenario` (`gm.rotation_numbers`) run all the frequencies together
# on the ensemble lanes. The monodromy matrices that the shooting and the continuation of
# that chapter use come from the `switch=(C, d)` integrator, which splits each RK4 step
# where the mesh or a bearing enters or leaves its dead zone (the ten switching functions
# $x_i = \pm 1$, located inside the step by the Illinois method).
#
# The model's right-hand side is checked, for every reading, against an independent
# plain-numpy transcription of the model page's equations, written from the paper and the
# model notes rather than from the package (`tests/model/reference_model.py`). The
# kernels are checked against independent transcriptions too (`bench/`, `make bench`):
# `bench/gear_rk4.c` transcribes the right-hand side and the RK4 loop in C,
# `bench/gear_ensemble.c` the ensemble (same block plan, tables and expressions),
# `bench/gear_py.py` the right-hand side in plain Python for scipy. The C program's
# parameter layout is compared with `gearmodel/model/layout.py`; the right-hand sides of
# C, Python and numba agree at random points for every friction law and reading; the C
# and numba loops reach the same final state after $10^5$ steps to rounding (about
# $10^{-14}$ relative; the Python right-hand side to about $10^{-13}$, having no fused
# multiply-add). The C builds of the tabulated ensemble are checked against the numba
# ensemble (bitwise equality expected), and the numba ensemble agrees with the direct path
# to about $10^{-12}$ (the tables' exact phase $\pi q/N$, no fused multiply-add).
# bench/README.md says what every row of the benchmark measures.

# %% [markdown]
# (sec-computing-determinism)=
# ## Determinism
#
# Every number of the book is reproducible bit for bit on the same machine:
#
# * **Noise.** The random perturbations of the paper's section 3.4 are drawn from a
#   seeded `numpy` generator outside the numba kernels: one value per window of length
#   $\tau = T/\lceil T/0.05 \rceil$ (`noise_mode="held"`, `noise_hold=0.05`), read by
#   every RK4 step that starts in it (at the book's step one window is one step), the
#   frequency perturbation integrated into the mesh phase; child $j$ of the seed's
#   `SeedSequence` drives frequency $j$ of a sweep, drawn in blocks in order (a window
#   that a block boundary cuts keeps its draw), so the stream, and every result, is the
#   same whatever the split of the frequencies into blocks or calls.
# * **Threads.** The sweep kernels run one call per thread over strided slices of the
#   frequencies, each integrating a thread-private copy of its state: the results are
#   bitwise the same on 1 and 2 threads (checked by the benchmarks and the tests), and
#   independent of the block fill and the vector width.
# * **Lanes and direct path.** The ensemble and the perturbed lanes equal the direct path
#   to rounding (`tests/model/test_ensemble.py`, `tests/model/test_perturbed_lanes.py`;
#   the {ref}`verification chapter <ch-verification>` compares the two engines on a
#   diagram). Both engines draw the same noise; the lanes evaluate the sines and cosines
#   with their own vectorised routine (within 2 ulp of the C library's), so the two runs
#   differ by rounding from the first step. A diagram with its exponent curve (`gm.bifurcation_and_lyapunov`) returns
#   bitwise what `gm.bifurcation` and `gm.lyapunov_curve` return, from one run of the
#   lanes: the exponent's fiducial trajectory is the diagram's, so only Benettin's
#   companion is extra (`tests/model/test_ensemble.py`). Both engines run their frequencies block after block, so a progress bar moves
#   and Ctrl-C stops within about a second; the split changes no bit.

# %% [markdown]
# (sec-computing-caches)=
# ## The caches
#
# * **Results.** Every sweep, map row and reading of the search is stored as an `.npz`
#   entry with a JSON header (`gearmodel.services.store`), keyed by a hash of its
#   parameters, its settings and the code version (a hash of the computational sources:
#   `gearmodel/api`, `model/`, `dynamics/`, `services/maps.py`), written atomically and
#   checksummed (the module's docstring says why not NetCDF); a bad or stale entry is
#   recomputed with a warning. `GEARMODEL_CACHE` sets the folder (default
#   `~/.cache/gearmodel`; `.cache/gearmodel` under `make`). A change to the computational
#   code gives a new code version, so its results are computed anew.
# * **Compiled code.** The kernels are compiled once per right-hand side into numba's
#   disk cache (`NUMBA_CACHE_DIR`; templates calling a global `rhs`, since numba cannot
#   cache a kernel that takes the function as an argument), so a new process, notebook or
#   dask worker loads them at once; a right-hand side defined in a notebook cell (no
#   source file) still works, compiled in every process. `make unit` compiles the
#   package's kernels once before the test workers start (`tools/warm_kernels.py`), so
#   that the workers do not each compile them.
# * **The book.** Each executed chapter in `book/` carries a key of its source, its
#   parameters, the package's sources, the committed data and the pinned requirements
#   (`gearmodel.paper.chapters.build_key`): `make book` executes only the chapters whose
#   key changed, so a rebuild with nothing changed only renders the HTML. Within a
#   chapter, every sweep is computed once per code version and then read from the results
#   cache: the best readings that {doc}`11_readings` recomputes as it is built, for one.

# %% [markdown]
# (sec-computing-dask)=
# ## Distributing the maps and the search
#
# One row of a regime map ({doc}`09_maps`) is one task for `dask.distributed` (a
# `LocalCluster` of worker processes on this machine by default; set
# `GEARMODEL_SCHEDULER=tcp://host:8786` or the chapter's `scheduler` parameter to use a
# cluster, or `"serial"`) and one cache entry, so an interrupted map resumes where it
# stopped and the result is bitwise the same as a computation in one process (the test
# suite checks both, `tests/services/test_maps.py` on a real `LocalCluster` whose worker
# it kills). The maps run on the ensemble engine, as the unperturbed diagrams of the
# results chapters do, several times faster than on the direct path (bench/RESULTS.md). The same maps come from the command line:
# `python -m gearmodel map --axis k_w --values 0:0.4:21 --engine auto -o kw.npz`.
#
# The search over the paper's readings ({doc}`11_readings`; `make search`, that is
# `gearmodel search --n 1024 --n-full 256 --rules V2`) draws the readings with a scrambled Sobol
# sequence (`scipy.stats.qmc`, seeded), the discrete readings as dimensions of the same
# sequence, and judges each by the scorecard's own judges (`gearmodel.paper.claims`, the
# same functions, not a copy) on 300-frequency diagrams with exponents, on the reading's
# own frequency axis: under the rules V2 the located fold where the reading's period-4
# orbit is born mapped onto 163.3 (the scorecard's rule), else its most favourable scale
# of the axis band ("profiled"), the source stored per reading; never a default.
# The readings run on the ensemble engine through the same dask path, each cached as it
# finishes, so that Ctrl-C and the same command resume the search.

# %% [markdown]
# (sec-computing-provenance)=
# ## The provenance of the committed search
#
# The search is committed as package data (`gearmodel/paper/readings/data/search.npz`:
# readings and verdicts only, with its seed and code version); `make search` recomputes
# it, and {doc}`11_readings` recomputes its best readings as the book is built. The
# file's metadata records what produced it; the table is read from it as this page is
# built (the run times are those of a 2-core machine).

# %%
glue.table("tab-computing-provenance", computing.provenance_markdown(search.meta, readings.SECTIONS))

# %% [markdown]
# :::{table} Provenance of the committed search over the paper's readings, from its metadata
# :name: tab-computing-provenance
#
# ```{glue:md} tab-computing-provenance
# :format: myst
# ```
# :::
#
# The code version is the results cache's key: a reading computed by an earlier run of
# the same code is read from the cache, not computed again, which is why the run that
# wrote the file computed only part of the readings it holds (bench/README.md gives the
# two runs and the search's throughput).

# %% [markdown]
# (sec-computing-tests)=
# ## The test suite
#
# `make test`, CI's command, runs, in order: the architecture contracts (`lint-imports`:
# the package's layers, cli > paper > viz > services > orbits > api > model > dynamics,
# its private modules, no import cycles); the package's kernels compiled once; nbval,
# re-executing every chapter of the book and comparing the outputs of the cells marked for
# checking; the unit tests not marked slow (`make unit`, `pytest` on two workers, reading
# the book's results from the cache nbval filled), among them a drift check of the
# chapters' sources against the executed notebooks (`tests/paper/test_book_sync.py`); and
# the browser tests
# (`tests/browser`, headless Chromium, offline: every chapter loads without JavaScript
# errors, the paper's figures are captioned and visible, MathJax renders from the book's
# own copy, links, images and anchors resolve). `make slow` runs the tests marked slow,
# which CI leaves out to stay within ten minutes: the bitwise recomputes of the search and
# of the stability study, the chapters rerun with changed parameters, the convergence
# orders and the exponents on long runs. The unit tests assert the properties the
# {ref}`verification chapter <ch-verification>` shows, and every new function gets a
# known-answer test on a small synthetic input.
