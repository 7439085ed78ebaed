format: jb-book
root: book/intro
parts:
  - caption: Foundations
    chapters:
      - file: book/prerequisites
      - file: book/conventions
      - file: book/notation
      - file: notebooks/01-two-arm-springs
  - caption: Nagai and Liu's procedure
    chapters:
      - file: notebooks/02-planar-procedure
      - file: notebooks/03-finite-elements
      - file: notebooks/04-force-redundancy
  - caption: The 3-PUU machine (Li and Xu)
    chapters:
      - file: notebooks/05-puu-stiffness
      - file: notebooks/06-eigenscrews
  - caption: Both papers on one machine
    chapters:
      - file: notebooks/07-spatial-procedure
  - caption: Your own mechanism
    chapters:
      - file: notebooks/08-own-mechanism
  - caption: Design and the loaded case
    chapters:
      - file: notebooks/09-designing-for-stiffness
      - file: notebooks/10-three-models-loaded
  - caption: Reference
    chapters:
      - file: book/errata
      - file: book/api/index
        sections:
          - file: book/api/errors-checks
          - file: book/api/springs
          - file: book/api/matrices
          - file: book/api/assembly
          - file: book/api/planar
          - file: book/api/spatial
          - file: book/api/jointspace
          - file: book/api/fea
          - file: book/api/puu
          - file: book/api/indices
          - file: book/api/screws
          - file: book/api/display
          - file: book/api/report
          - file: book/api/papers
          - file: book/api/plotting
          - file: book/api/widgets
          - file: book/api/player
          - file: book/api/design
          - file: book/api/vjm-loaded
      - file: book/bibliography
