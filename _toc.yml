format: jb-book
root: intro
parts:
  - caption: The model
    numbered: true
    chapters:
      - file: 00_model
  - caption: Results (the paper's section 3)
    numbered: true
    chapters:
      - file: 01_baseline
      - file: 02_temperature
      - file: 03_coulomb
      - file: 04_smoothed
      - file: 05_perturbation
  - caption: Confronting the paper
    numbered: true
    chapters:
      - file: 06_numerics
      - file: 07_verification
      - file: 08_scorecard
  - caption: Beyond the paper
    numbered: true
    chapters:
      - file: 09_maps
      - file: 10_scenario
      - file: 11_readings
  - caption: Appendix
    numbered: true
    chapters:
      - file: 12_computing
  # the list of the cited works (book/references.md), unnumbered, after the appendix; a
  # glob entry and not a file entry: the file entries are the chapters' notebooks
  # (gearmodel.paper.chapters.names)
  - numbered: false
    chapters:
      - glob: references
