format: jb-book
root: book/intro
parts:
  - caption: Foundations
    chapters:
      - file: book/conventions
      - file: notebooks/01-two-arm-springs
  - caption: Reference
    chapters:
      - file: book/errata
      - file: book/api
      - file: book/bibliography
