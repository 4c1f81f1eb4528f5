# A teacher's lessons on mOSD's learn frames (rs_symbol_grounding.teaching): three boxes
# seen in several scenes, the red one (Toppas), the yellow one (gittis) and the small green
# one, each pointed at (column, row of a pixel on it) and named. mOSD shows boxes and
# cylinders; the vocabulary's types are box, ball and person, so boxes are what is taught.
frames: ../../../data/mOSD
lessons:
  - {frame: learn/learn4.pcd, point: [193, 272], say: this is a yellow box}
  - {frame: learn/learn4.pcd, point: [295, 223], say: this is a red box}
  - {frame: learn/learn6.pcd, point: [249, 275], say: this is a green box}
  - {frame: learn/learn6.pcd, point: [251, 211], say: this is a red box}
  - {frame: learn/learn7.pcd, point: [250, 219], say: this is a red box}
  - {frame: learn/learn7.pcd, point: [241, 143], say: this is a green box}
  - {frame: learn/learn9.pcd, point: [282, 265], say: this is a green box}
  - {frame: learn/learn9.pcd, point: [269, 175], say: this is a red box}
  - {frame: learn/learn11.pcd, point: [304, 272], say: this is a yellow box}
  - {frame: learn/learn11.pcd, point: [211, 283], say: there is a green box}
  - {frame: learn/learn12.pcd, point: [304, 272], concept: {type: box, colour: yellow}}
  - {frame: learn/learn12.pcd, point: [177, 285], concept: {type: box, colour: red}}
