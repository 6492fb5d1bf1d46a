# A map YAML with comments wherever YAML allows them.
#image: wrong.pgm   (a commented-out key is not read)

image: tiny.pgm        # the image, relative to this file
resolution: 0.5  # m/cell
origin:                # lower-left pixel
  # x first
  - -1.5   # x
  - 2.0    # y
  # then yaw
  - 0.5    # yaw
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196   # the ROS1 default
mode: trinary
   # an indented comment at the end
