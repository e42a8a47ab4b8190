image: {width: 8, height: 8}
