# expect: <root>: the YAML is nested more than
# Hostile spec (issue 11): 50 nested lists (above MAX_YAML_DEPTH = 40, below Python's recursion limit).
name: yaml-nesting-50
plant: {kind: linear, states: [x], inputs: [u], A: [[0]], B: [[1]]}
notes: [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]
