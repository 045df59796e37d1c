# A flat along a narrow corridor: the 1.2 m corridor (clear width between the walls),
# a living room and a bedroom off it.  Units: metres, radians; x east, y north, z up.
# `carebook bench navigation` drives the robot along the corridor among people walking
# both ways, and through the living room's doorway past a person standing in it.
name: corridor
description: Flat along a 1.2 m corridor with a living room and a bedroom off it
walls: {height: 2.5, thickness: 0.1}
rooms:
  corridor: {rect: [0.0, 0.0, 9.0, 1.3]}
  living_room: {rect: [0.0, 1.3, 4.5, 5.5]}
  bedroom: {rect: [4.5, 1.3, 9.0, 5.5]}
doors:
  front: {at: [0.0, 0.65], width: 0.9, between: [corridor, outside], leaf: true}
  living_door: {at: [2.5, 1.3], width: 0.9, between: [corridor, living_room]}
  bedroom_door: {at: [6.5, 1.3], width: 0.9, between: [corridor, bedroom]}
furniture:
  dining_table:
    {label: table, room: living_room, center: [1.5, 4.2], size: [1.0, 0.8, 0.74],
     affordances: [supporting_surface], color: [0.55, 0.35, 0.2]}
  wall_shelf:
    {label: shelf, room: living_room, center: [4.25, 4.5], size: [0.3, 1.0, 1.8],
     affordances: [supporting_surface, storage], color: [0.45, 0.3, 0.2]}
  armchair:
    {label: armchair, room: living_room, center: [0.6, 2.2], size: [0.8, 0.8, 0.45],
     affordances: [sittable], color: [0.6, 0.2, 0.3]}
  bed:
    {label: bed, room: bedroom, center: [7.8, 4.2], size: [1.6, 2.0, 0.5],
     affordances: [sittable, lying], color: [0.8, 0.8, 0.9]}
objects:
  pill_box: {label: pill box, shape: box, size: [0.12, 0.08, 0.05], rests_on: wall_shelf, mass: 0.1,
             color: [0.9, 0.1, 0.1]}
  cup: {label: cup, shape: cylinder, size: [0.08, 0.08, 0.1], rests_on: dining_table,
        offset: [0.3, 0.2], mass: 0.2, color: [0.1, 0.3, 0.9]}
spots:
  medication_spot: {at: [1.5, 3.45]}
  armchair_seat: {at: [1.3, 2.2]}
  bed_side: {at: [6.6, 4.2]}
  front_door_inside: {at: [0.6, 0.65]}
  outside: {at: [-1.5, 0.65]}
  corridor_end: {at: [8.4, 0.65]}
charging_station: {at: [3.5, 2.0], yaw: 1.5708}
robot: {start: charging_station}
person: {start: armchair_seat}
sensors:
  - {id: motion_corridor, kind: motion, room: corridor}
  - {id: motion_living_room, kind: motion, room: living_room}
  - {id: motion_bedroom, kind: motion, room: bedroom}
  - {id: motion_medication, kind: motion, spot: medication_spot, radius: 0.8}
  - {id: front_door_contact, kind: contact, door: front}
schedule: {medication: ["09:00", "21:00"], night: ["22:00", "06:30"]}
