geometry: {width: 50 mm, height: 1 m, nx: 40}
