"""What the swbench check scripts share: one quick, validated JSON run of a benchmark."""
import subprocess


def quick_json_lines(swbench, benchmark):
    """The lines `swbench BENCHMARK --json --quick --validation` prints, or None (after
    printing why) when it fails or prints nothing."""
    run = subprocess.run([swbench, benchmark, "--json", "--quick", "--validation"],
                         capture_output=True, text=True, timeout=110)
    if run.returncode != 0:
        print(run.stdout, run.stderr, sep="\n")
        print(f"swbench exited with {run.returncode}")
        return None
    lines = [line for line in run.stdout.splitlines() if line.strip()]
    if not lines:
        print("swbench printed nothing")
        return None
    return lines
