robot: [unclosed
