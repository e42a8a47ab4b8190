image: {width: 8, height: 8}
? {a: 1}
: 2
camera: {position: [0, 0, 1], look_at: [0, 1, 1]}
