# expect: :4:1: error: a world file holds one YAML document, this is the second
name: first
---
name: second
