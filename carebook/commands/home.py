"""``carebook home`` — build a simulated home, describe it, export its 3D view."""

from __future__ import annotations

import argparse

from carebook.commands import arguments

HELP = "build a simulated home from a layout; print it and export a static 3D view (HTML)"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--layout", default="default",
                        help="layout name (default, apartment) or path to a .yaml file")
    parser.add_argument("--html", metavar="PATH", type=arguments.output_path,
                        help="write a self-contained meshcat page")
    parser.add_argument("--seed", type=arguments.seed, default=0,
                        help="seed of the person's routine")
    parser.add_argument("--start", default="19:00", help="start time HH:MM (default 19:00)")
    parser.add_argument("--run", metavar="MINUTES",
                        type=arguments.duration(maximum=7 * 24 * 60), default=0.0,
                        help="run the home for this many simulated minutes (animated in --html)")
    parser.add_argument("--script", help="scripted scenario, e.g. opens_door_2200")
    parser.add_argument("--camera", default="overview", choices=("top", "overview", "robot_eye"),
                        help="camera preset of the 3D view (default overview)")
    parser.add_argument("--map-xml", metavar="PATH", type=arguments.output_path,
                        help="write the semantic map as XML")


def run(args: argparse.Namespace) -> int:
    from carebook.home import Home, format_time

    with Home(args.layout, seed=args.seed, start=args.start, script=args.script) as home:
        layout = home.layout
        print(f"home {layout.name!r} from {layout.file}")
        print(f"  rooms: {', '.join(layout.rooms)}")
        print(f"  doors: {', '.join(layout.doors)} (front door: {home.front_door})")
        print(f"  furniture: {', '.join(layout.furniture)}")
        for name in layout.objects:
            print(f"  {home.semantic_map.where_is(name)}")
        print(f"  sensors: {', '.join(home.hub.sensor_ids)}")
        print(f"  medication at {', '.join(layout.medication_times)}; night "
              f"{layout.night[0]}-{layout.night[1]}")
        view = recorder = None
        if args.html:
            from carebook.ui.meshcat_view import EpisodeRecorder, HomeView

            view = HomeView(home)
            if args.run > 0:
                recorder = EpisodeRecorder(view, every=max(0.5, args.run * 60 / 600))
        if args.run > 0:
            t0 = home.clock.now
            home.advance(args.run * 60)
            for e in home.hub.events_since(t0):
                print(f"  {format_time(e.time)} {e.sensor} {e.value}")
        if args.map_xml:
            print(f"wrote {home.semantic_map.save(args.map_xml)}")
        if view is not None:
            if recorder is not None:
                recorder.finish()
            else:
                view.update()
            view.set_camera(args.camera)
            print(f"wrote {view.save_html(args.html)}")
    return 0
