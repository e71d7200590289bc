# expect: 2:8: binary data: byte 0xff
name: tÿ
