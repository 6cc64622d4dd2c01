; The seed problem of the ARM challenge (MISSION.md section 5): 4 bottles,
; 3 cans and 3 pouches on 4 table regions; every bottle goes into the bottle
; bin, cans and pouches into the can bin.
(define (problem recycle-seed)
  (:domain arm_domain)
  (:objects
    arm
    region1 region2 region3 region4
    bottle_bin can_bin
    bottle1 bottle2 bottle3 bottle4
    can1 can2 can3
    pouch1 pouch2 pouch3)
  (:init
    (robot arm)
    (area region1) (area region2) (area region3) (area region4)
    (position bottle_bin) (position can_bin)
    (object bottle1) (object bottle2) (object bottle3) (object bottle4)
    (object can1) (object can2) (object can3)
    (object pouch1) (object pouch2) (object pouch3)
    (bottle bottle1) (bottle bottle2) (bottle bottle3) (bottle bottle4)
    (can can1) (can can2) (can can3)
    (pouch pouch1) (pouch pouch2) (pouch pouch3)
    (at arm region1)
    (at bottle1 region1) (at can1 region1) (at pouch1 region1)
    (at bottle2 region2) (at can2 region2)
    (at bottle3 region3) (at pouch2 region3) (at can3 region3)
    (at bottle4 region4) (at pouch3 region4))
  (:goal (and
    (at bottle1 bottle_bin) (at bottle2 bottle_bin)
    (at bottle3 bottle_bin) (at bottle4 bottle_bin)
    (at can1 can_bin) (at can2 can_bin) (at can3 can_bin)
    (at pouch1 can_bin) (at pouch2 can_bin) (at pouch3 can_bin))))
