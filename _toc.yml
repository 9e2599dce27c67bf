# Table of contents (jb-book format). List only files that exist: a missing entry fails the build.
# Still to come: book/reading_motion (part "Solving and reading the motion", after newmark) and a
# part "Studies" with book/study1_global.
format: jb-book
root: book/intro
parts:
  - caption: Model
    numbered: true
    chapters:
      - file: book/beam_element
      - file: book/bearing
      - file: book/assembly
      - file: book/modal_verification
      - file: book/maneuver
  - caption: Solving and reading the motion
    numbered: true
    chapters:
      - file: book/newmark
  - caption: Appendix
    chapters:
      - file: book/performance
  - caption: Back matter
    chapters:
      - file: book/glossary
      - file: book/api
      - file: book/bibliography
