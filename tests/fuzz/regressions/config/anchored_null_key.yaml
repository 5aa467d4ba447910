geometry: {width: 50 mm, height: 1 m, nx: 40, ny: 150}
boundaries: {bottom: {gas_velocity: 1 m/s}}
particles: {&drag: {model: [a]}}
