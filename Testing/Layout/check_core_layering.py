"""Core's area folders are layers: a file of an area includes Core headers of the same area or
of the areas before it (Core/CMakeLists.txt's list) only, and always as "area/Concept.h".

usage: check_core_layering.py CORE_DIR AREA [AREA ...]   (exit 1 naming every offending line)
"""
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def offending_includes(core, areas):
    rank = {a: i for i, a in enumerate(areas)}
    problems = []
    for entry in sorted(os.listdir(core)):
        path = os.path.join(core, entry)
        if os.path.isfile(path) and entry != "CMakeLists.txt":
            problems.append("%s: a Core file outside the area folders" % entry)
        elif os.path.isdir(path) and entry not in rank:
            problems.append("%s/: a folder not in the list of areas" % entry)
    for area in areas:
        folder = os.path.join(core, area)
        for name in sorted(os.listdir(folder)) if os.path.isdir(folder) else []:
            with open(os.path.join(folder, name), encoding="utf-8") as f:
                for number, line in enumerate(f, 1):
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    target = m.group(1)
                    where = "%s/%s:%d" % (area, name, number)
                    head = target.split("/")[0]
                    if "/" not in target or head not in rank:
                        problems.append('%s: "%s" does not name its area' % (where, target))
                    elif not os.path.isfile(os.path.join(core, target)):
                        problems.append('%s: "%s" is not a Core header' % (where, target))
                    elif rank[head] > rank[area]:
                        problems.append('%s: "%s" includes a later area (%s after %s)'
                                        % (where, target, head, area))
    return problems


def main(argv):
    if len(argv) < 3:
        sys.stderr.write(__doc__)
        return 2
    problems = offending_includes(argv[1], argv[2:])
    for p in problems:
        print(p)
    print("%d areas, %d problems" % (len(argv) - 2, len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
