"""The verification testbed behind `make verify`.

Modules:
  registry  -- reads and checks the problem files (verification/<folder>/verify.toml)
  fields    -- plotfiles and references as arrays; error norms, averaging, order fits
  runs      -- the cached, parallel runs of cesf and cesf-exact
  report    -- acceptance verdicts, report.md, report.html and the gnuplot PNGs

The norms and orders follow the definitions of the C++ library (convergence/Norms.hpp,
convergence/Orders.hpp); docs/verification.md describes the whole.
"""
