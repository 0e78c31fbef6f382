"""The paper's study: its cases, the claims and the rules that judge them, the
computations of each chapter, the search over the paper's readings and the chapters'
runner. Imports the figures (:mod:`gearmodel.viz`) and below; only the command line
sits above it."""
