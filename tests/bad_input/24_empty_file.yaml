# expect-where: 1:1
# expect: empty
