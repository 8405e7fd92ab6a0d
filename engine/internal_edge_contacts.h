#pragma once
// Bullet's correction of contacts at a triangle mesh's internal edges, switched on per terrain
// object. A box (a foot) resting across the edge two coplanar triangles share meets each
// triangle on its own, and the box-triangle test can return the edge's direction instead of the
// face's: a foot across a 0.25 ramp's diagonal is pushed 0.11 off the face's normal (session 22,
// Env.SmoothInternalEdges...). btAdjustInternalEdgeContacts snaps such a contact's normal to the
// triangle's own using the btTriangleInfoMap that BulletTerrain builds. It does not rescue a box
// sunk centimetres deep across the edge (session 21's 12 kN spawn on that ramp): there the
// corrected normals cancel less, not more.

class btCollisionObject;

namespace unipoint {

// Marks `terrain` (whose shape is a BulletTerrain's btBvhTriangleMeshShape) for the correction
// and installs the contact-added callback that applies it. The callback is Bullet's global
// gContactAddedCallback, installed once and only ever set to the same function; it acts only on
// contacts of marked objects and writes nothing but the contact point, so worlds stepped on
// different threads do not share state through it.
void smooth_internal_edge_contacts(btCollisionObject* terrain);

}  // namespace unipoint
