parameters: {fast.threshold: 30}
---
parameters: {fast.threshold: 40}
