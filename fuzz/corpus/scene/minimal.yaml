room: {width: 4, height: 3}
home: [0.5, 0.5]
object: [3.5, 2.5]
