"""The book's support code: the study (cases and computations), the claims and
their verdicts, the figures, plotting, schematics and chapter reruns. Imports
the services and below; only the command line sits above it."""
