# Thin wrapper of the README's commands, so that it cannot drift from them.
name: test and publish the book
on:
  push:
    branches: [main]
  pull_request:
jobs:
  test:
    runs-on: ubuntu-latest
    # Debian with root, as on our CI machines: `make browser` installs Debian's chromium
    # with apt (Ubuntu's chromium is a snap, which a job cannot install)
    container: python:3.11-bookworm
    timeout-minutes: 120
    steps:
      - uses: actions/checkout@v4
      - run: make test      # unit tests, nbval of the book, HTML build (-W), browser tests
      - uses: actions/upload-pages-artifact@v3
        with:
          path: _build/html
  deploy:
    if: github.ref == 'refs/heads/main'
    needs: test
    runs-on: ubuntu-latest
    permissions:
      pages: write
      id-token: write
    environment:
      name: github-pages
    steps:
      - uses: actions/deploy-pages@v4
