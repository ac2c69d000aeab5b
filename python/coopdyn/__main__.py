"""``python3 -m coopdyn demo`` runs the built-in demo (two PUMA 560 holding a box);
``python3 -m coopdyn run FILE`` runs a scenario file. ``--json`` prints the summary as JSON."""

import argparse
import json
import sys

import coopdyn


def _print_summary(result: coopdyn.RunResult) -> None:
    summary = result.summary
    print(f"{summary.get('scenario', '')}: {result.kind} run, {result.status}")
    for key, value in summary.items():
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            print(f"  {key:40s} {value:.6g}")
    for name, table in result.tables.items():
        print(f"  {name:40s} {len(table)} rows × {len(table.columns)} columns")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python3 -m coopdyn", description=__doc__)
    commands = parser.add_subparsers(dest="command", required=True)
    demo = commands.add_parser("demo", help="run the built-in demo scenario")
    demo.add_argument("--json", action="store_true", help="print the summary as JSON")
    run = commands.add_parser("run", help="run a scenario file")
    run.add_argument("file")
    run.add_argument("--json", action="store_true", help="print the summary as JSON")
    args = parser.parse_args(argv)
    try:
        scenario = coopdyn.demo_scenario() if args.command == "demo" else coopdyn.load_scenario(args.file)
        result = coopdyn.run(scenario)
    except coopdyn.InputError as error:
        print(f"coopdyn: {error}", file=sys.stderr)
        return 1
    except coopdyn.RunFailed as error:
        print(f"coopdyn: {error}", file=sys.stderr)
        return 2
    except coopdyn.NumericalError as error:
        print(f"coopdyn: {error}", file=sys.stderr)
        return 3 if isinstance(error, coopdyn.InfeasibleError) else 2
    except KeyboardInterrupt:
        print("coopdyn: interrupted", file=sys.stderr)
        return 130
    if args.json:
        print(json.dumps(result.summary, indent=2))
    else:
        _print_summary(result)
    return 0


if __name__ == "__main__":
    sys.exit(main())
