# .pre-commit-config.yaml of a repository that keeps plant specs in specs/.
# Validates the specs a commit changes (schema, semantics, model checks: a few seconds per
# spec); the full `ctrlcheck verify` belongs in CI (github-actions.yml).
repos:
  - repo: https://github.com/OWNER/ctrlcheck   # the ctrlcheck repository
    rev: 0123456789abcdef0123456789abcdef01234567  # pin a commit (or a tag)
    hooks:
      - id: ctrlcheck-check-spec
        files: ^specs/.*\.ya?ml$
