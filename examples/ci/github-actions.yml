# .github/workflows/ctrlcheck.yml: verify every plant spec on each push (docs/ci.md).
# Exit codes: 0 pass, 1 a check failed, 2 bad spec or usage, 3 inconclusive, 4 internal error.
name: ctrlcheck
on: [push, pull_request]
jobs:
  verify:
    runs-on: ubuntu-latest
    env:
      # where ctrlcheck comes from: "." when this workflow lives in the ctrlcheck repository,
      # else a pinned commit of it, e.g. git+https://github.com/OWNER/ctrlcheck@<commit sha>
      CTRLCHECK_SOURCE: "."
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
          cache: pip
      - name: Install ctrlcheck
        run: python -m pip install "$CTRLCHECK_SOURCE"
      - name: ctrlcheck version
        id: ctrlcheck
        run: echo "version=$(ctrlcheck --version | cut -d' ' -f2)" >> "$GITHUB_OUTPUT"
      # No actions/cache of ~/.cache/ctrlcheck (derived models, SDP answers, compiled
      # simulators): those entries decide verdicts or run code, so ctrlcheck authenticates each
      # with a per-user key (~/.config/ctrlcheck/cache.key) that this job makes afresh and that
      # is never cached. A restored folder would only be rebuilt, with a warning; and caching
      # the key with it would let whoever can write the CI cache choose the verdict
      # (docs/cache.md, "CI caches"). Only pip's downloads are cached (setup-python above).
      - name: Verify the specs
        run: ctrlcheck verify specs/ --format github --junit ctrlcheck-junit.xml --json ctrlcheck.json --report reports/
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: ctrlcheck-results
          path: |
            ctrlcheck-junit.xml
            ctrlcheck.json
            reports/
