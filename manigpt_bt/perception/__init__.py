"""Perception: what the wrist camera sees, as labelled 2-D boxes and 3-D positions in the base frame.

``detection`` holds the :class:`Detection` type and the :class:`Detector` protocol,
``geometry`` turns a mask and depth into a base-frame position and size, ``sim_detector``
reads the simulator's segmentation, ``owlv2`` wraps an open-vocabulary detector.
"""
