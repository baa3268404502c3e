robot: parallel
legs: [
