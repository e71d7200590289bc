# expect: 2:1: scenario: must be a map of scenario keys
- name
- goal
