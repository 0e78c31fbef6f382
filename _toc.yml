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
      # the list of cited works (book/references.md), a page and not a chapter notebook:
      # a glob entry, since the file entries are the chapters (gearmodel.paper.chapters)
      - glob: references
