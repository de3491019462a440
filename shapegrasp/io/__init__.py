"""Reading RGB-D frames from files: colour, depth, masks, confidence maps, camera JSON."""
from .camera import CameraFile, read_camera, write_camera
from .frame import Frame, frame_to_observation, load_frame, make_observation, parse_in_points
from .images import check_same_size, default_depth_scale, read_confidence, read_depth, read_mask, read_rgb

__all__ = ["CameraFile", "read_camera", "write_camera", "Frame", "load_frame", "make_observation",
           "frame_to_observation", "parse_in_points", "check_same_size", "default_depth_scale",
           "read_rgb", "read_depth", "read_mask", "read_confidence"]
