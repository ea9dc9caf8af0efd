"""The replays a batch rendered (`replays: first`), brought into the report folder so that the
report stays whole when moved, copied or zipped: each replay.mp4 is hard-linked into
REPORT/replays/<world>/<method>/ (no extra space; copied when the batch is on another file
system), and its poster, the batch's still.png, beside it (a frame taken by ffmpeg when the
still is missing)."""
import os
import shutil
import subprocess


def bring(src, dst):
    """dst becomes src's bytes: a hard link where the file system allows, else a copy."""
    os.makedirs(os.path.dirname(dst), exist_ok=True)
    if os.path.exists(dst):
        os.remove(dst)
    try:
        os.link(src, dst)
    except OSError:
        shutil.copyfile(src, dst)


def poster_frame(video, dst):
    """The first frame of the video as a PNG (for a replay without a still)."""
    os.makedirs(os.path.dirname(dst), exist_ok=True)
    subprocess.run(["ffmpeg", "-v", "error", "-y", "-i", video, "-frames:v", "1",
                    "-map_metadata", "-1", "-bitexact", dst], check=True)


def collect(sources, worlds, methods, out_dir):
    """The replays in the batch folders, in the study's order of worlds and methods, brought
    into out_dir: a list of {world, method, video, poster} with paths relative to out_dir."""
    found = {}
    for src in sources:
        root = os.path.join(src, "replays")
        for w in worlds:
            for m in methods:
                d = os.path.join(root, w, m)
                if (w, m) not in found and os.path.isfile(os.path.join(d, "replay.mp4")):
                    found[(w, m)] = d
    out = []
    for (w, m), d in sorted(found.items(), key=lambda k: (worlds.index(k[0][0]),
                                                           methods.index(k[0][1]))):
        rel = os.path.join("replays", w, m)
        video, poster = os.path.join(rel, "replay.mp4"), os.path.join(rel, "poster.png")
        bring(os.path.join(d, "replay.mp4"), os.path.join(out_dir, video))
        still = os.path.join(d, "still.png")
        if os.path.isfile(still):
            bring(still, os.path.join(out_dir, poster))
        else:
            poster_frame(os.path.join(d, "replay.mp4"), os.path.join(out_dir, poster))
        out.append({"world": w, "method": m, "video": video, "poster": poster})
    return out
