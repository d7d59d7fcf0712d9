# Hooks other repositories can use (https://pre-commit.com/#creating-new-hooks):
#
#   repos:
#     - repo: https://github.com/<owner>/ctrlcheck
#       rev: <tag or commit>
#       hooks:
#         - id: ctrlcheck-check-spec
#           files: ^specs/.*\.ya?ml$
#
# `language: python`: pre-commit installs ctrlcheck (from this repository, at `rev`) into its
# own virtualenv, so ctrlcheck need not be on PATH. See docs/ci.md.
- id: ctrlcheck-check-spec
  name: ctrlcheck check-spec
  description: Validate plant specs (schema, semantics, model properties) without running the checks.
  entry: ctrlcheck check-spec
  language: python
  types: [yaml]
  files: (^|/)specs/.*\.ya?ml$
