"""The frames joined into an mp4 (H.264, yuv420p: what players and
browsers open) by the ffmpeg that the imageio-ffmpeg wheel ships."""

import numpy as np


class Video:
    """An mp4 written frame by frame from RGB arrays of one size (an odd
    width or height padded by a copy of the last column or row)."""

    def __init__(self, path, fps):
        self.path = path
        self.fps = fps
        self.writer = None
        self.frames = 0

    @staticmethod
    def even(image):
        """The image padded to an even width and height."""
        h, w = image.shape[:2]
        return np.pad(image, ((0, h % 2), (0, w % 2), (0, 0)), mode="edge")

    def add(self, image):
        import imageio_ffmpeg
        image = self.even(np.ascontiguousarray(image[..., :3],
                                               dtype=np.uint8))
        if self.writer is None:
            h, w = image.shape[:2]
            self.size = (w, h)
            self.writer = imageio_ffmpeg.write_frames(
                str(self.path), (w, h), fps=self.fps, codec="libx264",
                pix_fmt_in="rgb24", pix_fmt_out="yuv420p", quality=7,
                macro_block_size=2, ffmpeg_log_level="error")
            self.writer.send(None)
        self.writer.send(image)
        self.frames += 1

    def close(self):
        if self.writer is not None:
            self.writer.close()
            self.writer = None


def read_video(path):
    """(frames decoded, (width, height)) of a video file."""
    import imageio_ffmpeg
    reader = imageio_ffmpeg.read_frames(str(path))
    meta = next(reader)
    count = sum(1 for _ in reader)
    return count, tuple(meta["size"])
