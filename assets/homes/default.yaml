# carebook's default home: a single-storey house with a hall (front door), kitchen,
# living room and bedroom.  Units: metres, radians; x east, y north, z up.
# Rooms are axis-aligned rectangles [xmin, ymin, xmax, ymax]; walls are derived from
# the room outlines and doors cut gaps into them (carebook.home.layout).
name: default
description: House with hall, kitchen, living room and bedroom (seed 000 apartment, seed 001 §3.1)
walls: {height: 2.5, thickness: 0.1}
rooms:
  hall: {rect: [0.0, 0.0, 3.0, 4.0]}
  kitchen: {rect: [3.0, 0.0, 7.0, 3.5]}
  living_room: {rect: [3.0, 3.5, 7.0, 8.0]}
  bedroom: {rect: [0.0, 4.0, 3.0, 8.0]}
doors:
  # leaf: hinged (swings into the second room) or sliding (runs along its wall);
  # open: the state when the home is built (exterior doors start closed, others open);
  # closed_at_night: the person shuts it on going to bed
  front: {at: [0.0, 2.0], width: 0.9, between: [hall, outside], leaf: hinged}
  hall_kitchen: {at: [3.0, 1.5], width: 0.9, between: [hall, kitchen], leaf: sliding}
  hall_bedroom: {at: [1.5, 4.0], width: 0.9, between: [hall, bedroom], leaf: hinged,
                 closed_at_night: true}
  kitchen_living: {at: [5.0, 3.5], width: 1.0, between: [kitchen, living_room],
                   leaf: sliding}
  living_bedroom: {at: [3.0, 6.0], width: 0.9, between: [living_room, bedroom],
                   leaf: sliding}
furniture:
  kitchen_table:
    {label: table, room: kitchen, center: [5.0, 1.6], size: [1.2, 0.8, 0.75],
     affordances: [supporting_surface], color: [0.6, 0.4, 0.2]}
  high_shelf:
    {label: shelf, room: kitchen, center: [6.8, 2.6], size: [0.3, 0.9, 1.75],
     affordances: [supporting_surface, storage], color: [0.5, 0.35, 0.2]}
  kitchen_counter:
    {label: counter, room: kitchen, center: [4.6, 0.3], size: [2.0, 0.6, 0.9],
     affordances: [supporting_surface], color: [0.8, 0.8, 0.8]}
  sofa:
    {label: sofa, room: living_room, center: [5.0, 7.5], size: [1.8, 0.8, 0.45],
     affordances: [sittable], color: [0.3, 0.4, 0.6]}
  coffee_table:
    {label: table, room: living_room, center: [5.0, 6.1], size: [1.0, 0.6, 0.45],
     affordances: [supporting_surface], color: [0.6, 0.4, 0.2]}
  bed:
    {label: bed, room: bedroom, center: [1.0, 6.9], size: [1.4, 2.0, 0.5],
     affordances: [sittable, lying], color: [0.85, 0.85, 0.7]}
  hall_cabinet:
    {label: cabinet, room: hall, center: [2.7, 0.3], size: [0.5, 0.5, 0.9],
     affordances: [supporting_surface], color: [0.5, 0.35, 0.2]}
objects:
  pill_box: {label: pill box, shape: box, size: [0.12, 0.08, 0.05], rests_on: high_shelf, mass: 0.1,
             color: [0.9, 0.1, 0.1]}
  cup: {label: cup, shape: cylinder, size: [0.08, 0.08, 0.1], rests_on: kitchen_table,
        offset: [-0.3, 0.1], mass: 0.2, color: [0.1, 0.3, 0.9]}
spots:
  # where the person stands or sits for an activity [x, y]
  medication_spot: {at: [5.0, 2.35]}
  sofa_seat: {at: [5.0, 6.85]}
  bed_side: {at: [2.1, 6.9]}
  front_door_inside: {at: [0.6, 2.0]}
  outside: {at: [-1.5, 2.0]}
  kitchen_counter_front: {at: [4.6, 1.0]}
charging_station: {at: [6.55, 4.0], yaw: 3.14159}
robot: {start: charging_station}
person: {start: sofa_seat}
sensors:
  - {id: motion_hall, kind: motion, room: hall}
  - {id: motion_kitchen, kind: motion, room: kitchen}
  - {id: motion_living_room, kind: motion, room: living_room}
  - {id: motion_bedroom, kind: motion, room: bedroom}
  - {id: motion_medication, kind: motion, spot: medication_spot, radius: 0.8}
  - {id: front_door_contact, kind: contact, door: front}
schedule: {medication: ["08:00", "20:00"], night: ["21:00", "07:00"]}
