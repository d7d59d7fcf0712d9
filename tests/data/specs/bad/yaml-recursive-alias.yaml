# expect: <root>: recursive YAML alias
# Hostile spec (issue 11): an anchor used inside itself (a cyclic document).
name: yaml-recursive-alias
plant: {kind: linear, states: [x], inputs: [u], A: [[0]], B: [[1]]}
notes: &a [*a]
