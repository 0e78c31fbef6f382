"""The book's and the command line's figures: one style (:mod:`.plotting`) and the
drawings of computed results. Imports the services and below, never the paper's study."""
