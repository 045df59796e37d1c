# A one-bedroom apartment: entrance corridor, open kitchen-living room, bedroom,
# bathroom.  The pill box is kept on a high shelf in the living area.  Same schema as
# default.yaml (carebook.home.layout); nothing in carebook is specific to one layout.
name: apartment
description: One-bedroom apartment with an open kitchen-living room and a bathroom
walls: {height: 2.6, thickness: 0.12}
rooms:
  entrance: {rect: [0.0, 0.0, 1.6, 5.0]}
  kitchen_living: {rect: [1.6, 0.0, 8.0, 4.5]}
  bedroom: {rect: [1.6, 4.5, 5.5, 8.0]}
  bathroom: {rect: [5.5, 4.5, 8.0, 8.0]}
doors:
  # leaves as in default.yaml: hinged ones swing into the second room of `between`
  entry: {at: [0.8, 0.0], width: 1.0, between: [entrance, outside], leaf: hinged}
  entrance_living: {at: [1.6, 2.5], width: 1.0, between: [entrance, kitchen_living],
                    leaf: sliding}
  living_bedroom: {at: [3.0, 4.5], width: 0.9, between: [kitchen_living, bedroom],
                   leaf: hinged}
  living_bathroom: {at: [7.0, 4.5], width: 0.8, between: [kitchen_living, bathroom],
                    leaf: hinged}
furniture:
  dining_table:
    {label: table, room: kitchen_living, center: [3.5, 2.0], size: [1.0, 1.0, 0.74],
     affordances: [supporting_surface], color: [0.55, 0.35, 0.2]}
  wall_shelf:
    {label: shelf, room: kitchen_living, center: [7.8, 2.0], size: [0.3, 1.0, 1.8],
     affordances: [supporting_surface, storage], color: [0.45, 0.3, 0.2]}
  armchair:
    {label: armchair, room: kitchen_living, center: [6.0, 3.9], size: [0.8, 0.8, 0.45],
     affordances: [sittable], color: [0.6, 0.2, 0.3]}
  kitchenette:
    {label: counter, room: kitchen_living, center: [5.5, 0.3], size: [2.4, 0.6, 0.9],
     affordances: [supporting_surface], color: [0.85, 0.85, 0.85]}
  bed:
    {label: bed, room: bedroom, center: [4.4, 6.8], size: [1.6, 2.0, 0.5],
     affordances: [sittable, lying], color: [0.8, 0.8, 0.9]}
  bathroom_cabinet:
    {label: cabinet, room: bathroom, center: [7.7, 7.0], size: [0.4, 0.6, 0.85],
     affordances: [supporting_surface], color: [0.9, 0.9, 0.9]}
objects:
  pill_box: {label: pill box, shape: box, size: [0.12, 0.08, 0.05], rests_on: wall_shelf, mass: 0.1,
             color: [0.9, 0.1, 0.1]}
  cup: {label: cup, shape: cylinder, size: [0.08, 0.08, 0.1], rests_on: dining_table,
        offset: [0.3, 0.3], mass: 0.2, color: [0.1, 0.3, 0.9]}
spots:
  medication_spot: {at: [3.5, 2.85]}
  armchair_seat: {at: [6.0, 3.1]}
  bed_side: {at: [3.3, 6.8]}
  front_door_inside: {at: [0.8, 0.6]}
  outside: {at: [0.8, -1.5]}
  kitchenette_front: {at: [5.5, 1.0]}
charging_station: {at: [2.0, 4.1], yaw: -1.5708}
robot: {start: charging_station}
person: {start: armchair_seat}
sensors:
  - {id: motion_entrance, kind: motion, room: entrance}
  - {id: motion_kitchen_living, kind: motion, room: kitchen_living}
  - {id: motion_bedroom, kind: motion, room: bedroom}
  - {id: motion_bathroom, kind: motion, room: bathroom}
  - {id: motion_medication, kind: motion, spot: medication_spot, radius: 0.8}
  - {id: entry_door_contact, kind: contact, door: entry}
schedule: {medication: ["09:00", "21:00"], night: ["22:00", "06:30"]}
