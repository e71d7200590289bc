# expect: 1:1: empty file
# nothing else here
