# Build the rotorlab book with the README's commands and publish _build/html on GitHub Pages.
# Enable it once in the repository: Settings -> Pages -> Source: "GitHub Actions".
# Pull requests build and test only; pushes to main (and manual runs) also deploy.
name: book

on:
  push:
    branches: [main]
  pull_request:
  workflow_dispatch:

permissions:
  contents: read
  pages: write
  id-token: write

concurrency:
  group: pages-${{ github.ref }}
  cancel-in-progress: true

jobs:
  build:
    runs-on: ubuntu-latest
    timeout-minutes: 180
    env:
      MPLBACKEND: Agg
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
          cache: pip
          cache-dependency-path: environment.txt
      # rotorlab's sweep cache and numba's kernels: their keys hold rotorlab's code fingerprint and
      # the library versions, so an entry of older code is never read, only kept
      - uses: actions/cache@v4
        with:
          path: |
            .rotorlab_cache
            .numba_cache
          key: rotorlab-caches-${{ hashFiles('rotorlab/**', 'environment.txt') }}
          restore-keys: rotorlab-caches-
      - name: Set up .venv from environment.txt
        run: make setup
      - name: Unit tests and every notebook under nbval
        run: make test
      - name: Build the HTML book (every warning an error)
        run: make book
      - uses: actions/upload-pages-artifact@v3
        with:
          path: _build/html

  deploy:
    if: github.event_name != 'pull_request' && github.ref == 'refs/heads/main'
    needs: build
    runs-on: ubuntu-latest
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - id: deployment
        uses: actions/deploy-pages@v4
