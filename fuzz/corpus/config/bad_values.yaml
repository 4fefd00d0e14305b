name: x
motion: {start: [1], goal: [2], duration: -1}
