name: "a\0b"
frames:
  folder: x
