# Table of contents (jb-book format). List only files that exist: a missing entry fails the build.
format: jb-book
root: book/intro
parts:
  - caption: Getting started
    numbered: true
    chapters:
      - file: book/how_to_use
      - file: book/jeffcott
  - caption: Model
    numbered: true
    chapters:
      - file: book/beam_element
      - file: book/bearing
      - file: book/assembly
      - file: book/modal_verification
      - file: book/maneuver
      - file: book/other_maneuvers
  - caption: Solving and reading the motion
    numbered: true
    chapters:
      - file: book/newmark
      - file: book/reading_motion
      - file: book/floquet
  - caption: "Rotordynamics: the core"
    numbered: true
    chapters:
      - file: book/rigid_rotor
      - file: book/internal_damping
      - file: book/fluid_film
      - file: book/critical_speeds_design
      - file: book/balancing
      - file: book/runup
      - file: book/directional_spectra
  - caption: Studies
    numbered: true
    chapters:
      - file: book/study1_global
      - file: book/study2_load_factor
      - file: book/study3_bearing_parameters
      - file: book/identification
  - caption: Appendix
    chapters:
      - file: book/performance
      - file: book/classification
      - file: book/audit
  - caption: Back matter
    chapters:
      - file: book/glossary
      - file: book/api
      - file: book/bibliography
