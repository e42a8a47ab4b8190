wind: {speed: 3}
