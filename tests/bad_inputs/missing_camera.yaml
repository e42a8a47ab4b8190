image: {width: 64, height: 36}
lighting: lit
