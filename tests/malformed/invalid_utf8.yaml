# expect: :2:10: error: not a YAML text file: byte 0xFF is not printable UTF-8 text
name: badÿþname
