kind: auv
shape: {type: box, size: [1, 0.5, 0.3]}
unknown: free
