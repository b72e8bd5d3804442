/**
 * Real robots: URDF files read into the project's ChainSpec (urdf.ts), with the small XML reader
 * that keeps each element's line for the error messages (xml.ts). Pure TypeScript, no DOM and no
 * three.js, so that it runs in Node (the tests) as in the page.
 */
export {
  chainFromURDF,
  defaultTip,
  defaultTips,
  parseURDF,
  pathToTip,
  URDFError,
  usableTips,
  type URDFChainOptions,
  type URDFJoint,
  type URDFJointType,
  type URDFLink,
  type URDFMimic,
  type URDFRobot,
} from './urdf.ts';
export { parseXml, XmlError, type XmlElement } from './xml.ts';
export {
  linkAttachments,
  MESH_FORMATS,
  meshFormat,
  readVisuals,
  resolveMesh,
  type LinkAttachment,
  type MeshFormat,
  type MeshSource,
  type URDFGeometry,
  type URDFVisual,
} from './visuals.ts';
