# The same three boxes in other scenes (mOSD learn and test frames no lesson shows): what
# perception taught by mosd_lessons.yaml should name them.
frames: ../../../data/mOSD
lessons:
  - {frame: learn/learn8.pcd, point: [257, 349], say: this is a red box}
  - {frame: learn/learn8.pcd, point: [236, 255], say: this is a green box}
  - {frame: learn/learn10.pcd, point: [230, 288], say: this is a green box}
  - {frame: learn/learn10.pcd, point: [272, 183], say: this is a red box}
  - {frame: learn/learn13.pcd, point: [298, 272], say: this is a yellow box}
  - {frame: learn/learn13.pcd, point: [214, 234], say: this is a green box}
  - {frame: learn/learn14.pcd, point: [280, 263], say: this is a yellow box}
  - {frame: learn/learn14.pcd, point: [264, 142], say: this is a green box}
  - {frame: learn/learn15.pcd, point: [294, 346], say: this is a green box}
  - {frame: learn/learn15.pcd, point: [277, 248], say: this is a yellow box}
  - {frame: test/test0.pcd, point: [358, 288], say: this is a yellow box}
  - {frame: test/test1.pcd, point: [341, 313], say: this is a yellow box}
  - {frame: test/test3.pcd, point: [334, 305], say: this is a yellow box}
  - {frame: test/test11.pcd, point: [294, 317], say: this is a green box}
  - {frame: test/test14.pcd, point: [317, 233], say: this is a green box}
